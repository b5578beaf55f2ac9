//! Why a command failed, and the exit code each reason gets: a script can tell a machine
//! without a usable GPU (3) from a mistyped lesson or a file it could not write (1); clap's
//! own usage errors exit with 2.

use crate::render::RenderError;

/// Why a command failed.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// What was asked for does not exist or cannot be used: a lesson, a view, an exercise,
    /// an answer that is not JSON.
    #[error("{0}")]
    Input(String),
    /// No picture or timing without a GPU (or the GPU failed on the way).
    #[error(transparent)]
    Gpu(#[from] RenderError),
    /// The GPU cannot run the particles' compute step.
    #[error("{0}")]
    Compute(String),
    /// A file could not be read or written.
    #[error("cannot write {path}: {source}")]
    File {
        path: String,
        source: std::io::Error,
    },
    /// Standard output could not be written (a closed pipe is not an error: see
    /// [`print_out`](super::commands::print_out)).
    #[error("cannot write the output: {0}")]
    Output(#[from] std::io::Error),
    /// The picture could not be encoded as PNG.
    #[error("cannot encode the PNG: {0}")]
    Png(#[from] png::EncodingError),
    /// The window could not be opened.
    #[error("the window could not be opened: {0}")]
    App(#[from] eframe::Error),
    /// Some of the fuzzer's inputs failed (they are in the printed summary).
    #[error("{0} inputs failed")]
    FuzzFailures(usize),
}

impl CliError {
    /// The process exit code: 3 when the GPU is missing or cannot do the work, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            Self::Gpu(_) | Self::Compute(_) => 3,
            _ => 1,
        }
    }

    /// A file error at `path`.
    pub fn file(path: &str) -> impl FnOnce(std::io::Error) -> Self + '_ {
        move |source| Self::File {
            path: path.to_owned(),
            source,
        }
    }
}
