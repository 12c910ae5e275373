//! A missing adapter is a typed error naming what exists, never a panic.
//! (Its own test binary: it changes the process environment.)

#[test]
fn an_adapter_that_does_not_exist_is_a_typed_error() {
    std::env::set_var("WGPU_ADAPTER_NAME", "no adapter has this name");
    match lighting_core::gpu::GpuContext::new() {
        Err(e @ lighting_core::gpu::GpuError::NoAdapter { .. }) => {
            let msg = e.to_string();
            assert!(msg.contains("no adapter has this name"), "{msg}");
        }
        Err(other) => panic!("expected NoAdapter, got {other}"),
        Ok(ctx) => panic!("an adapter named like that exists: {}", ctx.adapter_name()),
    }
    std::env::remove_var("WGPU_ADAPTER_NAME");
}
