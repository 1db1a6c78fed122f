//! The chunks the weighted sums gather their row blocks into, shared by the four- and
//! eight-lane sums.

use wide::f64x4;

/// Row blocks (four rows each) gathered per chunk. The humanoid's scratch (56 stored
/// monomials, 15 joints and 3 inputs over 16 blocks) takes 37 KiB and stays in the first-level
/// cache while the sums run over it; 8 and 32 blocks were measured slower.
pub(crate) const CHUNK_BLOCKS: usize = 16;

/// One quantity's values over a chunk's row blocks.
pub(crate) type Chunk = [f64x4; CHUNK_BLOCKS];

/// Two joints' values over a chunk's row blocks, block by block: joint 2i's four lanes, then
/// joint 2i + 1's, side by side as the eight-lane cross terms read them.
pub(crate) type PairChunk = [[f64x4; 2]; CHUNK_BLOCKS];
