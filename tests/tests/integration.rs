//! lighting-core inside an app's own wgpu setup, with nothing but what
//! lighting-core re-exports: the app opens its device through
//! `lighting_core::wgpu`, wraps it, and runs evaluation and parity on it.
//! And glam stays as users have it without lighting-core.

use lighting_core::gpu::{GpuContext, GpuError};
use lighting_core::{light, parity, wgpu};

#[test]
fn glam_keeps_its_simd_layout_for_dependants() {
    assert_eq!(std::mem::align_of::<lighting_core::glam::Vec4>(), 16);
    assert_eq!(std::mem::align_of::<lighting_core::glam::Mat4>(), 16);
}

/// The app's own device, on the adapter the environment selects; `None`
/// only where there is no adapter, which `LIGHTING_REQUIRE_GPU=1` makes a
/// failure. A device request that fails is one too.
fn app_device() -> Option<(wgpu::Adapter, wgpu::Device, wgpu::Queue)> {
    let found = any_app_device();
    assert!(
        found.is_some() || std::env::var("LIGHTING_REQUIRE_GPU").as_deref() != Ok("1"),
        "LIGHTING_REQUIRE_GPU=1 but no adapter for the app's device"
    );
    found
}

fn any_app_device() -> Option<(wgpu::Adapter, wgpu::Device, wgpu::Queue)> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::PRIMARY,
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter =
        pollster_block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .ok()?;
    let (device, queue) =
        pollster_block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
            .expect("the adapter grants a device with the default limits");
    Some((adapter, device, queue))
}

/// A minimal executor for wgpu's futures (they complete once polled on
/// native back ends), so the app needs no executor crate.
fn pollster_block_on<F: std::future::Future>(f: F) -> F::Output {
    use std::task::{Context, Poll, Waker};
    let mut f = std::pin::pin!(f);
    let mut cx = Context::from_waker(Waker::noop());
    loop {
        if let Poll::Ready(v) = f.as_mut().poll(&mut cx) {
            return v;
        }
        std::thread::yield_now();
    }
}

#[test]
fn an_apps_own_device_runs_eval_and_parity() {
    let Some((adapter, device, queue)) = app_device() else {
        return;
    };
    let ctx = GpuContext::from_wgpu(&adapter, device, queue).unwrap();
    let args: Vec<(f32, f32, f32, f32)> = (0..64)
        .map(|i| (i as f32 * 0.5, 1.0, 0.09, 0.032))
        .collect();
    let g = ctx.eval(light::kernels::attenuation, &args).unwrap();
    assert_eq!(g.len(), 64);
    let r = parity::check(&ctx, light::kernels::attenuation, &args).unwrap();
    assert!(r.violations.is_empty(), "{r}");
    // The app still owns and uses the same device and queue.
    let buf = ctx.device().create_buffer(&wgpu::BufferDescriptor {
        label: Some("app buffer"),
        size: 16,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::UNIFORM,
        mapped_at_creation: false,
    });
    ctx.queue().write_buffer(&buf, 0, &[0u8; 16]);
    ctx.queue().submit([]);
    // And a render, on the same device.
    use lighting_core::scene::{self, presets, GBuffer, Shading};
    let s = presets::default_scene();
    let g = GBuffer::of(&s, 32, 24).expect("a G-buffer of this size");
    let shading = Shading::of_scene(&s).unwrap();
    let image = scene::render_gpu(&ctx, &shading, &g).unwrap();
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    let c = scene::compare(&g, &image, &cpu);
    assert!(c.complete(), "{c:?}");
}

#[test]
fn destroying_a_context_on_an_apps_device_leaves_the_device_alive() {
    let Some((adapter, device, queue)) = app_device() else {
        return;
    };
    let (app_device, app_queue) = (device.clone(), queue.clone());
    let ctx = GpuContext::from_wgpu(&adapter, device, queue).unwrap();
    let args = [(1.0f32, 1.0f32, 0.0f32, 0.0f32)];
    assert_eq!(ctx.eval(light::kernels::attenuation, &args).unwrap(), [1.0]);
    assert_eq!(ctx.kept_buffers().0, 1);
    ctx.destroy();
    assert!(matches!(
        ctx.eval(light::kernels::attenuation, &args),
        Err(lighting_core::gpu::GpuError::DeviceLost(_))
    ));
    // It keeps nothing on the app's device.
    assert_eq!(ctx.kept_buffers(), (0, 0));
    // The app's device still works: another context on it evaluates.
    let again = GpuContext::from_wgpu(&adapter, app_device, app_queue).unwrap();
    assert_eq!(
        again.eval(light::kernels::attenuation, &args).unwrap(),
        [1.0]
    );
}

#[test]
fn a_device_without_room_for_the_kernels_is_a_typed_error() {
    let Some((adapter, _, _)) = app_device() else {
        return;
    };
    // A device whose limits allow no storage buffer at all.
    let limits = wgpu::Limits {
        max_storage_buffers_per_shader_stage: 0,
        ..wgpu::Limits::downlevel_webgl2_defaults()
    };
    // Limits below the adapter's are always granted.
    let (device, queue) = pollster_block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_limits: limits,
        ..Default::default()
    }))
    .expect("a device with lower limits");
    match GpuContext::from_wgpu(&adapter, device, queue) {
        Err(GpuError::Unsuitable { limit, .. }) => {
            assert_eq!(limit, "max_storage_buffers_per_shader_stage")
        }
        other => panic!("expected Unsuitable, got {other:?}"),
    }
}

#[test]
fn a_struct_and_an_array_bound_through_generated_declarations_read_back_bit_for_bit() {
    use lighting_core::buffers::{ArrayError, Binding, BindingKind};
    use lighting_core::domains::{self, Domain};
    use lighting_core::light::{PointLight, SpotLight};
    use wgpu::util::DeviceExt;
    let Some(ctx) =
        lighting_core::gpu::test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
    else {
        return;
    };
    let p: PointLight = domains::point_light_args(Domain::Typical, 1)[0].0;
    let spots: Vec<SpotLight> = domains::spot_light_args(Domain::Typical, 3)
        .iter()
        .map(|a| a.0)
        .collect();
    let stage = wgpu::ShaderStages::COMPUTE;
    let one = Binding::of_struct(&p, "lamp", 0, 0, BindingKind::Uniform, stage).unwrap();
    let many = Binding::of_array(&spots, "spots", 0, 1, BindingKind::Storage, stage).unwrap();
    assert!(matches!(
        Binding::of_struct(&p, "lamp; fn x(", 0, 0, BindingKind::Uniform, stage),
        Err(ArrayError::InvalidName { .. })
    ));
    // A uniform array binds all its elements: the layout says so.
    let uniform = Binding::of_array(&spots, "u", 0, 5, BindingKind::Uniform, stage).unwrap();
    assert!(
        matches!(uniform.layout.ty, wgpu::BindingType::Buffer { min_binding_size: Some(m), .. }
        if m.get() as usize == uniform.bytes.len())
    );
    assert_eq!(
        lighting_core::buffers::uniform_array_wgsl::<SpotLight>(0, 0, "u", 0),
        Err(ArrayError::ZeroCapacity)
    );
    let wgsl = format!(
        "{}\n{}\n{}\n@group(0) @binding(2) var<storage, read_write> out: array<u32>;\n\
         @compute @workgroup_size(1) fn main() {{\n\
         out[0] = bitcast<u32>(lamp.position.x); out[1] = bitcast<u32>(lamp.position.z);\n\
         out[2] = bitcast<u32>(lamp.quadratic); out[3] = lamp.clamp_to_one;\n\
         for (var i = 0u; i < 3u; i++) {{\n\
           out[4u + 3u * i] = bitcast<u32>(spots[i].direction.y);\n\
           out[5u + 3u * i] = bitcast<u32>(spots[i].fade_scale);\n\
           out[6u + 3u * i] = bitcast<u32>(spots[i].point.colour.z);\n\
         }}\n}}\n",
        lighting_core::select(lighting_core::light::ITEMS, &["PointLight", "SpotLight"]).unwrap(),
        one.wgsl,
        many.wgsl
    );
    let device = ctx.device();
    let out_entry = wgpu::BindGroupLayoutEntry {
        binding: 2,
        visibility: stage,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: false },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    };
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: None,
        entries: &[one.layout, many.layout, out_entry],
    });
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: None,
        source: wgpu::ShaderSource::Wgsl(wgsl.into()),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: None,
        layout: Some(
            &device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: None,
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            }),
        ),
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let buf = |bytes: &[u8], usage| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: bytes,
            usage,
        })
    };
    let ub = buf(&one.bytes, wgpu::BufferUsages::UNIFORM);
    let sb = buf(&many.bytes, wgpu::BufferUsages::STORAGE);
    let ob = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: 13 * 4,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let rb = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: 13 * 4,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: ub.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: sb.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: ob.as_entire_binding(),
            },
        ],
    });
    let mut enc = device.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.dispatch_workgroups(1, 1, 1);
    }
    enc.copy_buffer_to_buffer(&ob, 0, &rb, 0, 13 * 4);
    let idx = ctx.queue().submit([enc.finish()]);
    rb.slice(..).map_async(wgpu::MapMode::Read, |_| {});
    device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(idx),
            timeout: None,
        })
        .unwrap();
    let got: Vec<u32> = bytemuck::cast_slice(&rb.get_mapped_range(..).unwrap()).to_vec();
    let mut want = vec![
        p.position.x.to_bits(),
        p.position.z.to_bits(),
        p.quadratic.to_bits(),
        p.clamp_to_one,
    ];
    for s in &spots {
        want.extend([
            s.direction.y.to_bits(),
            s.fade_scale.to_bits(),
            s.point.colour.z.to_bits(),
        ]);
    }
    assert_eq!(got, want);
}

/// On a device with WebGPU's downlevel limits (four storage buffers per
/// stage), a kernel with four slices (six buffers) and a render with two
/// (five) are typed errors naming the limit, not a panic in the app's
/// uncaptured-error handler.
#[test]
fn more_storage_buffers_than_the_device_offers_is_a_typed_error() {
    use lighting_core::scene::{self, presets, GBuffer, RenderError, Shading};
    use lighting_tests::wide_slices as w;
    let Some((adapter, _, _)) = app_device() else {
        return;
    };
    let (device, queue) = pollster_block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_limits: wgpu::Limits::downlevel_defaults(),
        ..Default::default()
    }))
    .expect("a device with the downlevel limits");
    assert_eq!(device.limits().max_storage_buffers_per_shader_stage, 4);
    let ctx = GpuContext::from_wgpu(&adapter, device, queue).unwrap();
    let one = vec![1.0f32];
    let k = w::kernels::four.with((one.clone(), one.clone(), one.clone(), one.clone()));
    match ctx.eval(&k, &[(1.0,)]) {
        Err(
            e @ GpuError::TooManyBindings {
                storage_buffers: 6,
                max: 4,
                ..
            },
        ) => {
            assert!(
                e.to_string()
                    .contains("max_storage_buffers_per_shader_stage"),
                "{e}"
            )
        }
        other => panic!("expected TooManyBindings, got {other:?}"),
    }
    // A render with two slices: five buffers in the fragment stage.
    let s = presets::default_scene();
    let g = GBuffer::of(&s, 8, 6).expect("a G-buffer of this size");
    let shading = Shading::of_model_slices(
        w::kernels::surface,
        (one.clone(), vec![lighting_core::glam::Vec3::Y]),
        s.camera.eye,
    )
    .unwrap();
    match scene::render_gpu(&ctx, &shading, &g) {
        Err(RenderError::Gpu(GpuError::TooManyBindings {
            storage_buffers: 5,
            max: 4,
            ..
        })) => {}
        other => panic!("expected TooManyBindings, got {:?}", other.err()),
    }
    // What fits (one slice: three buffers) still runs on the same context.
    let near =
        lighting_tests::many_lights::kernels::nearest.with((vec![lighting_core::glam::Vec3::X],));
    let d = ctx
        .eval(&near, &[(lighting_core::glam::Vec3::ZERO,)])
        .unwrap();
    assert_eq!(d, vec![1.0]);
}

/// An app's own render pipeline, its own fragment shader calling the
/// model's WGSL, checked per pixel against the derived bounds with one
/// call: `scene::compare_target` reads the target back and compares it
/// with the model's CPU function on the app's G-buffer.
#[test]
fn an_apps_own_render_pipeline_is_compared_with_the_model_per_pixel() {
    use lighting_core::scene::{self, GBuffer, Shading};
    use lighting_tests::user_shading;
    let Some((adapter, device, queue)) = app_device() else {
        return;
    };
    let s = scene::presets::default_scene();
    let g = GBuffer::of(&s, 40, 30).unwrap();
    let eye = s.camera.eye;
    // The app's shader: the model's function, the app's bindings and entry points.
    let wgsl = format!(
        "{}\n@group(0) @binding(0) var<storage, read> gbuf: array<vec4<f32>>;\n\
         @group(0) @binding(1) var<uniform> eye_width: vec4<f32>;\n\
         @vertex fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {{\n\
             let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));\n\
             return vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0);\n}}\n\
         @fragment fn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {{\n\
             let k = (u32(p.y) * u32(eye_width.w) + u32(p.x)) * 3u;\n\
             if gbuf[k].w == 0.0 {{ return vec4<f32>(0.0, 0.0, 0.0, 1.0); }}\n\
             return vec4<f32>(shade(gbuf[k].xyz, gbuf[k + 1u].xyz, gbuf[k + 2u].xyz, eye_width.xyz), 1.0);\n}}\n",
        lighting_core::select(user_shading::ITEMS, &["shade"]).unwrap()
    );
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: None,
        source: wgpu::ShaderSource::Wgsl(wgsl.as_str().into()),
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: None,
        layout: None,
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::TextureFormat::Rgba32Float.into())],
        }),
        primitive: Default::default(),
        depth_stencil: None,
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    });
    let buffer = |bytes: &[u8], usage| {
        let b = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: bytes.len() as u64,
            usage: usage | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        queue.write_buffer(&b, 0, bytes);
        b
    };
    let words = g.words();
    let gbuf = buffer(
        lighting_core::bytemuck::cast_slice(&words),
        wgpu::BufferUsages::STORAGE,
    );
    let frame = buffer(
        lighting_core::bytemuck::cast_slice(&[eye.x, eye.y, eye.z, g.width as f32]),
        wgpu::BufferUsages::UNIFORM,
    );
    let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: gbuf.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: frame.as_entire_binding(),
            },
        ],
    });
    let target = device.create_texture(&wgpu::TextureDescriptor {
        label: None,
        size: wgpu::Extent3d {
            width: g.width,
            height: g.height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba32Float,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = target.create_view(&Default::default());
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: None,
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.draw(0..3, 0..1);
    }
    queue.submit([encoder.finish()]);
    // The lighting-specific part: wrap the device, describe the function
    // the shader called, compare.
    let ctx = GpuContext::from_wgpu(&adapter, device, queue).unwrap();
    let shading = Shading::of_model(user_shading::WGSL, user_shading::kernels::shade, eye).unwrap();
    let c = scene::compare_target(&ctx, &target, &g, &shading).unwrap();
    assert!(c.complete(), "{c}");
    assert_eq!(c.pixels, g.surface_pixels());
    assert!(c.bounded_pixels > 0, "{c}");
    assert!(c.to_string().contains("complete"), "{c}");
    // A target of another format or size is a typed error.
    let small = GBuffer::of(&s, 20, 15).unwrap();
    assert!(matches!(
        scene::compare_target(&ctx, &target, &small, &shading),
        Err(scene::RenderError::Target {
            size: (40, 30),
            gbuffer: (20, 15),
            ..
        })
    ));
}
