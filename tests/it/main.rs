//! Every integration test, in one binary (one link of the crate instead of eight): the
//! command line run as a process, the fuzz corpus, random input to the UI (monkey), README's
//! key tables, random links (states), the texts against the facts (teaching), the UI through
//! egui_kittest, and pictures on a software GPU (render, one file per subject).

mod cli;
mod code;
mod fuzz;
mod monkey;
mod readme;
mod render;
mod states;
mod teaching;
mod ui;
