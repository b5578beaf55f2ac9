//! Copying a view's picture back to the CPU (PNG export, headless renders, tests).

use std::sync::{Arc, Mutex};

use egui_wgpu::wgpu;

use super::RenderError;

/// An 8-bit RGBA picture, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Picture {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Picture {
    /// The pixel at (x, y), or `None` outside the picture.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = ((y * self.width + x) * 4) as usize;
        self.rgba.get(i..i + 4).map(|p| [p[0], p[1], p[2], p[3]])
    }

    /// PNG file contents.
    pub fn encode_png(&self) -> Result<Vec<u8>, png::EncodingError> {
        let mut bytes = Vec::new();
        {
            let mut encoder = png::Encoder::new(&mut bytes, self.width, self.height);
            encoder.set_color(png::ColorType::Rgba);
            encoder.set_depth(png::BitDepth::Eight);
            encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
            encoder.write_header()?.write_image_data(&self.rgba)?;
        }
        Ok(bytes)
    }

    /// Reads a PNG (used by tests comparing against references).
    pub fn decode_png(bytes: &[u8]) -> Result<Self, DecodeError> {
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = decoder.read_info()?;
        let size = reader.output_buffer_size().ok_or(DecodeError::TooLarge)?;
        let mut buffer = vec![0; size];
        let info = reader.next_frame(&mut buffer)?;
        if info.color_type != png::ColorType::Rgba || info.bit_depth != png::BitDepth::Eight {
            return Err(DecodeError::NotRgba8);
        }
        buffer.truncate(info.buffer_size());
        Ok(Self {
            width: info.width,
            height: info.height,
            rgba: buffer,
        })
    }
}

/// Why a PNG is not a [`Picture`].
#[derive(Debug, thiserror::Error)]
pub enum DecodeError {
    #[error("not a PNG: {0}")]
    Png(#[from] png::DecodingError),
    #[error("the image is too large")]
    TooLarge,
    #[error("expected 8-bit RGBA")]
    NotRgba8,
}

type MapResult = Arc<Mutex<Option<Result<(), wgpu::BufferAsyncError>>>>;

/// A copy of a texture on its way to the CPU.
pub struct Readback {
    buffer: wgpu::Buffer,
    width: u32,
    height: u32,
    padded_row: u32,
    mapped: MapResult,
}

impl Readback {
    /// Copies `texture` (RGBA8, `size` pixels) into a buffer and starts mapping it.
    pub fn start(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        size: [u32; 2],
    ) -> Self {
        let [width, height] = size;
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = (width * 4).div_ceil(align) * align;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lousa readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("lousa readback copy"),
        });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        queue.submit([encoder.finish()]);
        let mapped: MapResult = Arc::new(Mutex::new(None));
        let sink = Arc::clone(&mapped);
        buffer
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |result| {
                if let Ok(mut slot) = sink.lock() {
                    *slot = Some(result);
                }
            });
        Self {
            buffer,
            width,
            height,
            padded_row,
            mapped,
        }
    }

    /// The picture once the GPU is done, `None` while it is still on its way.
    pub fn try_take(&self) -> Option<Result<Picture, RenderError>> {
        let state = self.mapped.lock().ok()?.clone()?;
        Some(state.map_err(RenderError::from).and_then(|()| self.read()))
    }

    fn read(&self) -> Result<Picture, RenderError> {
        let view = self.buffer.slice(..).get_mapped_range()?;
        let row = (self.width * 4) as usize;
        let mut rgba = Vec::with_capacity(row * self.height as usize);
        for y in 0..self.height as usize {
            let start = y * self.padded_row as usize;
            rgba.extend_from_slice(&view[start..start + row]);
        }
        drop(view);
        self.buffer.unmap();
        Ok(Picture {
            width: self.width,
            height: self.height,
            rgba,
        })
    }

    /// Blocks until the copy is done (native only).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn wait(self, device: &wgpu::Device) -> Result<Picture, RenderError> {
        device.poll(wgpu::PollType::Wait {
            submission_index: None,
            timeout: Some(std::time::Duration::from_secs(30)),
        })?;
        self.try_take().unwrap_or(Err(RenderError::Unfinished))
    }
}
