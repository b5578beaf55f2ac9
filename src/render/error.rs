//! What can go wrong between a scene and its picture, for callers that act on it: the
//! command line exits with its own code when there is no GPU, the app says the export
//! failed and why.

use egui_wgpu::wgpu;

/// Why a picture could not be rendered or read back.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No adapter on the backends asked for (none at all, or `WGPU_BACKEND` names one this
    /// machine lacks).
    #[error("no GPU adapter found (install mesa-vulkan-drivers for a software one)")]
    NoAdapter,
    /// The adapter would not open a device within WebGL2's limits.
    #[error("could not open the GPU device: {0}")]
    Device(#[from] wgpu::RequestDeviceError),
    /// Waiting for the GPU failed (it was lost, or took longer than the timeout).
    #[error("the GPU did not finish: {0}")]
    Poll(#[from] wgpu::PollError),
    /// The picture's buffer could not be mapped for reading (the device is gone).
    #[error("the picture could not be copied back from the GPU")]
    Map(#[from] wgpu::BufferAsyncError),
    /// The mapped buffer could not be read.
    #[error("the picture's copy could not be read: {0}")]
    MappedRange(#[from] wgpu::MapRangeError),
    /// The GPU returned from its wait without the copy done.
    #[error("the GPU did not finish the copy")]
    Unfinished,
}
