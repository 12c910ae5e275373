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

/// The app's own device, on the adapter the environment selects.
fn app_device() -> Option<(wgpu::Adapter, wgpu::Device, wgpu::Queue)> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::PRIMARY,
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter =
        pollster_block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .ok()?;
    let (device, queue) =
        pollster_block_on(adapter.request_device(&wgpu::DeviceDescriptor::default())).ok()?;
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
        assert!(
            std::env::var("LIGHTING_REQUIRE_GPU").as_deref() != Ok("1"),
            "LIGHTING_REQUIRE_GPU=1 but no adapter for the app's device"
        );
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
