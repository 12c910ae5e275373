use lighting_core::gpu::GpuContext;
use lighting_core::wgpu;
use std::time::Instant;
fn main() {
    let ctx = GpuContext::new().unwrap();
    let d = ctx.device();
    let buf = d.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: 4 * 8192,
        usage: wgpu::BufferUsages::STORAGE,
        mapped_at_creation: false,
    });
    for path in std::env::args().skip(1) {
        let src = std::fs::read_to_string(&path).unwrap();
        let t = Instant::now();
        let m = d.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: None,
            source: wgpu::ShaderSource::Wgsl(src.into()),
        });
        let p = d.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: None,
            layout: None,
            module: &m,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        let tc = t.elapsed().as_secs_f64();
        let bg = d.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &p.get_bind_group_layout(0),
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buf.as_entire_binding(),
            }],
        });
        let mut enc = d.create_command_encoder(&Default::default());
        {
            let mut pass = enc.begin_compute_pass(&Default::default());
            pass.set_pipeline(&p);
            pass.set_bind_group(0, &bg, &[]);
            pass.dispatch_workgroups(1, 1, 1);
        }
        ctx.queue().submit([enc.finish()]);
        d.poll(wgpu::PollType::wait_indefinitely()).unwrap();
        println!(
            "{path}: create {tc:.3} s, total {:.3} s",
            t.elapsed().as_secs_f64()
        );
    }
}
