//! Stepping particles with a compute shader, where the adapter can compute (native Vulkan,
//! Metal, DX12; not WebGL2). The shader and its uniform come from the lesson (the same
//! formulas as the CPU step); this module owns the storage buffers — the particles'
//! columns, which the particle draw can read as vertex buffers without a trip to the CPU —
//! and records the dispatches.

use egui_wgpu::wgpu;
use wgpu::util::DeviceExt;

/// The float columns the shader steps: x, y, z, vx, vy, vz, age.
pub const FLOAT_COLUMNS: usize = 7;

/// Whether a device can run the step: compute shaders and eight storage buffers a stage.
pub fn supported(device: &wgpu::Device) -> bool {
    device.limits().max_storage_buffers_per_shader_stage > FLOAT_COLUMNS as u32
        && device.limits().max_compute_workgroups_per_dimension > 0
}

/// A compute shader and the particles it steps in place.
pub struct ColumnCompute {
    pipeline: wgpu::ComputePipeline,
    uniform: wgpu::Buffer,
    columns: Vec<wgpu::Buffer>,
    bind_group: wgpu::BindGroup,
    count: u32,
    workgroup_size: u32,
}

/// The particles to start from: seven float columns and the generation column.
pub struct Columns<'a> {
    pub floats: [&'a [f32]; FLOAT_COLUMNS],
    pub generation: &'a [u32],
}

impl ColumnCompute {
    /// Uploads the columns and builds the pipeline. `shader` binds the uniform at 0, the
    /// float columns at 1..=7 and the generation at 8, all in group 0.
    pub fn new(
        device: &wgpu::Device,
        shader: &str,
        entry_point: &str,
        workgroup_size: u32,
        params: &[u8],
        columns: &Columns,
    ) -> Result<Self, String> {
        if !supported(device) {
            return Err("this GPU cannot run compute shaders with storage buffers".to_owned());
        }
        let count = columns.generation.len();
        if columns.floats.iter().any(|c| c.len() != count) {
            return Err("the particle columns differ in length".to_owned());
        }
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lousa particle step"),
            source: wgpu::ShaderSource::Wgsl(shader.into()),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("lousa particle step"),
            layout: None,
            module: &module,
            entry_point: Some(entry_point),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            cache: None,
        });
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lousa particle params"),
            contents: params,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let usage = wgpu::BufferUsages::STORAGE
            | wgpu::BufferUsages::VERTEX
            | wgpu::BufferUsages::COPY_SRC
            | wgpu::BufferUsages::COPY_DST;
        // Empty buffers cannot be bound: one padding element keeps the layout valid.
        let padded = |bytes: &[u8]| {
            if bytes.is_empty() {
                vec![0; 4]
            } else {
                bytes.to_vec()
            }
        };
        let mut buffers: Vec<wgpu::Buffer> = columns
            .floats
            .iter()
            .map(|column| {
                device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some("lousa particle column"),
                    contents: &padded(bytemuck::cast_slice(column)),
                    usage,
                })
            })
            .collect();
        buffers.push(
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("lousa particle generation"),
                contents: &padded(bytemuck::cast_slice(columns.generation)),
                usage,
            }),
        );
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: 0,
            resource: uniform.as_entire_binding(),
        }];
        for (i, buffer) in buffers.iter().enumerate() {
            entries.push(wgpu::BindGroupEntry {
                binding: i as u32 + 1,
                resource: buffer.as_entire_binding(),
            });
        }
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("lousa particle step"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        });
        Ok(Self {
            pipeline,
            uniform,
            columns: buffers,
            bind_group,
            count: u32::try_from(count).map_err(|_| "too many particles".to_owned())?,
            workgroup_size: workgroup_size.max(1),
        })
    }

    /// New parameters for the next steps (same layout as at creation).
    pub fn set_params(&self, queue: &wgpu::Queue, params: &[u8]) {
        queue.write_buffer(&self.uniform, 0, params);
    }

    /// Records `steps` steps: one dispatch each (wgpu orders them, each sees the last).
    pub fn record(&self, encoder: &mut wgpu::CommandEncoder, steps: u32) {
        if self.count == 0 || steps == 0 {
            return;
        }
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("lousa particle steps"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        let groups = self.count.div_ceil(self.workgroup_size);
        for _ in 0..steps {
            pass.dispatch_workgroups(groups, 1, 1);
        }
    }

    /// The buffers x, y, z, vx, vy, vz, age, generation (usable as vertex buffers).
    pub fn buffers(&self) -> &[wgpu::Buffer] {
        &self.columns
    }

    pub fn count(&self) -> u32 {
        self.count
    }

    /// Copies the float columns back (native only: it waits for the GPU).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn read_back(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<Vec<Vec<f32>>, String> {
        let bytes = u64::from(self.count) * 4;
        if bytes == 0 {
            return Ok(vec![Vec::new(); FLOAT_COLUMNS]);
        }
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("lousa particle read back"),
        });
        let staging: Vec<wgpu::Buffer> = self.columns[..FLOAT_COLUMNS]
            .iter()
            .map(|column| {
                let staging = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("lousa particle staging"),
                    size: bytes,
                    usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                encoder.copy_buffer_to_buffer(column, 0, &staging, 0, bytes);
                staging
            })
            .collect();
        queue.submit([encoder.finish()]);
        for buffer in &staging {
            buffer.slice(..).map_async(wgpu::MapMode::Read, |_| {});
        }
        device
            .poll(wgpu::PollType::Wait {
                submission_index: None,
                timeout: Some(std::time::Duration::from_mins(1)),
            })
            .map_err(|e| e.to_string())?;
        staging
            .iter()
            .map(|buffer| {
                let data = buffer
                    .slice(..)
                    .get_mapped_range()
                    .map_err(|e| format!("{e:?}"))?;
                let column: Vec<f32> = bytemuck::cast_slice(&data).to_vec();
                drop(data);
                buffer.unmap();
                Ok(column)
            })
            .collect()
    }
}
