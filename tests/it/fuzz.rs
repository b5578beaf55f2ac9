//! The fuzzing corpus: links `lousa fuzz` found interesting (each made the app say something
//! no earlier input had), replayed through the same check in every test run — no panic, the
//! state re-read unchanged, nothing non-finite. `cargo xtask fuzz` adds to it.

#[test]
fn every_input_of_the_corpus_passes_the_fuzzing_check() {
    let corpus = include_str!("../fuzz/corpus.jsonl");
    let mut lessons = lousa::lessons::registry();
    let mut fresh = lousa::lessons::registry();
    let mut count = 0;
    for (n, line) in corpus
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let input: String =
            serde_json::from_str(line).unwrap_or_else(|e| panic!("corpus line {}: {e}", n + 1));
        if let Err(why) = lousa::fuzz::check(&mut lessons, &mut fresh, &input) {
            panic!("corpus line {}: {input:?}: {why}", n + 1);
        }
        count += 1;
    }
    assert!(count >= 50, "only {count} inputs in the corpus");
}
