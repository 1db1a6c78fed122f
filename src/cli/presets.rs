//! `babble presets`

use babble::experiment::preset;

pub fn main() {
    for p in preset::all() {
        println!("{:<16} {}", p.name, p.description());
    }
}
