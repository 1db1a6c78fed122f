//! The engine's seeded random streams, read many words at a time: the same numbers, in the
//! same order, as drawing them one by one from the trial's ChaCha stream.

pub(crate) mod chacha_words;
pub(crate) mod read_ahead;
pub(crate) mod standard_normals;
