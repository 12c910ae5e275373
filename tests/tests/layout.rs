//! Struct layout: the GPU twin of every struct, proven by a GPU round trip
//! through a uniform and a storage buffer.

use lighting_core::glam::{Vec2, Vec3, Vec4};
use lighting_core::{GpuStruct, GpuValue};
use lighting_tests::shapes;

fn sample<T>(f: impl Fn(f32) -> T) -> [T; 4] {
    std::array::from_fn(|i| f(i as f32 + 1.0))
}

fn words<T: GpuValue>(values: &[T; 4]) -> Vec<u32> {
    let mut w = Vec::new();
    for v in values {
        v.write_words(&mut w);
    }
    w
}

#[test]
fn layouts_match_wgsl_rules() {
    use std::mem::size_of;
    // vec3 (12 bytes, align 16) then f32 shares the 16-byte slot.
    assert_eq!(size_of::<shapes::gpu::Vec3ThenF32>(), 16);
    // f32 then vec3: the vec3 starts at 16.
    assert_eq!(std::mem::offset_of!(shapes::gpu::F32ThenVec3, v), 16);
    assert_eq!(size_of::<shapes::gpu::F32ThenVec3>(), 32);
    assert_eq!(std::mem::offset_of!(shapes::gpu::Vec2ThenVec3, b), 16);
    assert_eq!(std::mem::offset_of!(shapes::gpu::Nested, inner), 16);
    assert_eq!(std::mem::offset_of!(shapes::gpu::Nested, tail), 32);
    assert_eq!(std::mem::offset_of!(shapes::gpu::ArrayOfVec3, count), 48);
    // The layout is stated with padding members, never with attributes a
    // consumer may drop (naga's writers and naga_oil do).
    assert!(
        shapes::WGSL.contains("    head: f32,\n    _pad_a: u32,\n    _pad_b: u32,\n    _pad_c: u32,\n    inner: Inner,"),
        "{}",
        shapes::WGSL
    );
    assert!(
        !shapes::WGSL.contains("@align") && !shapes::WGSL.contains("@size"),
        "{}",
        shapes::WGSL
    );
}

macro_rules! round_trip {
    ($name:ident, $ty:ty, $make:expr) => {
        #[test]
        fn $name() {
            let values: [$ty; 4] = sample($make);
            // Kernels take the struct as its GPU twin's bytes, and read it back
            // from them unchanged.
            for v in &values {
                let mut w = Vec::new();
                lighting_core::GpuValue::write_words(v, &mut w);
                let twin = GpuStruct::to_gpu(v);
                let bytes: &[u8] = bytemuck::bytes_of(&twin);
                let twin_words: Vec<u32> = bytes
                    .chunks_exact(4)
                    .map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
                    .collect();
                assert_eq!(w, twin_words);
                assert_eq!(w.len(), <$ty as lighting_core::GpuValue>::WORDS);
                let back = <$ty as lighting_core::GpuValue>::read_words(&w);
                assert_eq!(format!("{back:?}"), format!("{v:?}"));
            }
            let Some(ctx) = lighting_core::gpu::test_context().expect("GPU required") else {
                return;
            };
            let (uniform, storage) = ctx.round_trip(&values).expect("round trip");
            let expected = words(&values);
            assert_eq!(
                uniform,
                expected,
                "uniform layout of {} on {}",
                <$ty as GpuStruct>::WGSL_NAME,
                ctx.adapter_name()
            );
            assert_eq!(
                storage,
                expected,
                "storage layout of {} on {}",
                <$ty as GpuStruct>::WGSL_NAME,
                ctx.adapter_name()
            );
        }
    };
}

round_trip!(vec3_then_f32, shapes::Vec3ThenF32, |x| {
    shapes::Vec3ThenF32 {
        v: Vec3::new(x, x + 0.5, x + 0.25),
        s: -x,
    }
});
round_trip!(f32_then_vec3, shapes::F32ThenVec3, |x| {
    shapes::F32ThenVec3 {
        s: x * 3.0,
        v: Vec3::new(-x, x, 7.0),
    }
});
round_trip!(vec2_then_vec3, shapes::Vec2ThenVec3, |x| {
    shapes::Vec2ThenVec3 {
        a: Vec2::new(x, 2.0 * x),
        b: Vec3::splat(x + 9.0),
    }
});
round_trip!(nested, shapes::Nested, |x| shapes::Nested {
    head: x,
    inner: shapes::Inner {
        v: Vec3::new(1.0, x, 3.0)
    },
    tail: 100.0 + x
});
round_trip!(array_of_vec3, shapes::ArrayOfVec3, |x| {
    shapes::ArrayOfVec3 {
        points: [Vec3::splat(x), Vec3::new(x, 0.0, -x), Vec3::X * x],
        count: x as u32,
    }
});
round_trip!(mixed, shapes::Mixed, |x| shapes::Mixed {
    a: x as u32,
    b: x / 3.0,
    c: -(x as i32),
    d: Vec4::new(x, 1.0, 2.0, 3.0),
    e: 0xdead_0000 + x as u32,
    f: Vec2::new(-x, x)
});

#[test]
fn struct_kernels_agree_with_the_cpu() {
    let Some(ctx) = lighting_core::gpu::test_context().expect("GPU required") else {
        return;
    };
    let args: Vec<(shapes::Nested, f32)> = (0..64)
        .map(|i| {
            (
                shapes::Nested {
                    head: i as f32,
                    inner: shapes::Inner {
                        v: Vec3::new(i as f32, 1.0, -2.0),
                    },
                    tail: 0.5,
                },
                0.25 * i as f32,
            )
        })
        .collect();
    let report = lighting_core::parity::check(&ctx, shapes::kernels::shift, &args).expect("parity");
    println!("{report}");
    report.assert_within_bounds();
    let arrays: Vec<(shapes::ArrayOfVec3, u32)> = (0..16)
        .map(|i| {
            (
                shapes::ArrayOfVec3 {
                    points: [Vec3::splat(i as f32), Vec3::X, Vec3::Y * 3.0],
                    count: 3,
                },
                i % 3,
            )
        })
        .collect();
    let gpu = ctx.eval(shapes::kernels::pick, &arrays).expect("eval");
    for (a, g) in arrays.iter().zip(gpu) {
        assert_eq!(shapes::pick(a.0, a.1), g, "pick{a:?}");
    }
}

#[test]
fn array_declarations_validate_with_the_struct() {
    use lighting_core::buffers;
    use lighting_core::light::{self, PointLight, SpotLight};
    let wgsl = format!(
        "{}\n{}\n{}\n@compute @workgroup_size(1) fn main() {{ let a = points[0].position; let b = spots[1].direction; _ = a + b; }}\n",
        lighting_core::select(light::ITEMS, &["PointLight", "SpotLight"]).unwrap(),
        buffers::uniform_array_wgsl::<PointLight>(0, 0, "points", 8).unwrap(),
        buffers::storage_array_wgsl::<SpotLight>(0, 1, "spots").unwrap(),
    );
    let module = naga::front::wgsl::parse_str(&wgsl)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&wgsl)));
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&wgsl)));
    let p = lighting_core::domains::point_light_args(lighting_core::domains::Domain::Typical, 3)
        .into_iter()
        .map(|a| a.0)
        .collect::<Vec<_>>();
    let bytes = buffers::uniform_array_bytes(&p, 8).unwrap();
    assert_eq!(bytes.len(), 8 * buffers::stride::<PointLight>());
    assert_eq!(
        buffers::storage_array_bytes(&p).len(),
        3 * buffers::stride::<PointLight>()
    );
    assert_eq!(buffers::stride::<PointLight>() % 16, 0);
    assert!(matches!(
        buffers::uniform_array_bytes(&p, 2),
        Err(buffers::ArrayError::TooMany { .. })
    ));
    assert!(matches!(
        buffers::uniform_array_bytes(&p, 100_000),
        Err(buffers::ArrayError::TooLarge { .. })
    ));
    // A capacity whose product with the stride would wrap: too large, not
    // a panic and not a small buffer.
    for capacity in [usize::MAX, usize::MAX / 16 + 2] {
        assert!(matches!(
            buffers::uniform_array_bytes(&p, capacity),
            Err(buffers::ArrayError::TooLarge { .. })
        ));
    }
}

round_trip!(point_light, lighting_core::light::PointLight, |x| {
    lighting_core::light::PointLight {
        colour: Vec3::new(x, 0.5, 0.25),
        ambient_intensity: 0.1 * x,
        position: Vec3::new(-x, x, 2.0 * x),
        diffuse_intensity: x,
        constant: 1.0,
        linear: 0.09 * x,
        quadratic: 0.032,
        clamp_to_one: x as u32 % 2,
    }
});
round_trip!(spot_light, lighting_core::light::SpotLight, |x| {
    lighting_core::light::SpotLight {
        point: lighting_core::light::PointLight {
            colour: Vec3::new(x, 1.5 * x, 2.5 * x),
            ambient_intensity: 0.3 * x,
            position: Vec3::new(x, 1.0, -x),
            diffuse_intensity: 1.25,
            constant: 1.0 + x,
            linear: 0.07 * x,
            quadratic: x,
            clamp_to_one: 1,
        },
        direction: Vec3::new(0.5 * x, -1.0, 0.25),
        cos_cutoff: 0.9,
        one_minus_cos_cutoff: 0.1 * x,
        fade_scale: 10.0 / x,
    }
});
round_trip!(
    directional_light,
    lighting_core::light::DirectionalLight,
    |x| lighting_core::light::DirectionalLight {
        colour: Vec3::new(x, 2.0 * x, 3.0 * x),
        ambient_intensity: x,
        direction: Vec3::new(0.75, -1.0, x),
        diffuse_intensity: -x,
    }
);
round_trip!(material, lighting_core::light::Material, |x| {
    lighting_core::light::Material {
        specular_intensity: x,
        shininess: 32.0 * x,
    }
});

round_trip!(scalar_arrays, shapes::ScalarArrays, arrays);

/// A function on a struct with padded arrays, on the GPU: elements read and
/// written, arrays read and written whole, the struct built from literals.
#[test]
fn padded_arrays_survive_a_kernel() {
    let args: Vec<(shapes::ScalarArrays, f32)> = (1..=64)
        .map(|i| {
            let x = i as f32 * 0.37;
            (
                shapes::ScalarArrays {
                    weights: [x, 1.0 - x, 0.5 * x],
                    uv: [Vec2::new(x, -x), Vec2::new(2.0, x * x)],
                    ids: [i, 2 * i + 1],
                    offsets: [-(i as i32), i as i32],
                    tail: x,
                },
                0.25 * x,
            )
        })
        .collect();
    // The CPU result, worked by hand for the first input.
    let (a, t) = args[0];
    let cpu = shapes::blend(a, t);
    assert_eq!(cpu.ids, [a.ids[0] + a.ids[1], a.ids[1]]);
    assert_eq!(cpu.offsets, [a.offsets[1], a.offsets[0]]);
    assert_eq!(cpu.uv[1].x, a.weights[0]);
    assert_eq!(cpu.weights[0], t);
    let Some(ctx) = lighting_core::gpu::test_context().expect("GPU required") else {
        return;
    };
    let r = lighting_core::parity::check(&ctx, shapes::kernels::blend, &args).expect("parity");
    println!("{r}");
    r.assert_within_bounds();
    assert_eq!(r.bounded, args.len(), "{r}");
    let gpu = ctx.eval(shapes::kernels::blend, &args).expect("eval");
    for ((a, t), g) in args.iter().zip(&gpu) {
        let c = shapes::blend(*a, *t);
        // Integer and copied lanes agree exactly.
        assert_eq!(g.ids, c.ids);
        assert_eq!(g.offsets, c.offsets);
        assert_eq!(g.uv[1].x.to_bits(), c.uv[1].x.to_bits());
        assert_eq!(g.weights[0].to_bits(), c.weights[0].to_bits());
    }
}

fn arrays(x: f32) -> shapes::ScalarArrays {
    shapes::ScalarArrays {
        weights: [x, 2.0 * x, -x],
        uv: [Vec2::new(x, 0.5), Vec2::new(-x, 3.0 * x)],
        ids: [x as u32, 7 * x as u32],
        offsets: [-(x as i32), 3],
        tail: 0.125 * x,
    }
}

round_trip!(holder, shapes::Holder, |x| {
    shapes::Holder {
        head: x,
        arrays: arrays(x + 1.0),
        many: [arrays(x + 2.0), arrays(x + 3.0)],
        last: [x, -x, 0.5 * x],
    }
});

/// Padded arrays in a nested struct and in an array of structs, through a
/// kernel: every lane is a copy, so the GPU must return the CPU's bits.
#[test]
fn nested_padded_arrays_survive_a_kernel() {
    let args: Vec<(shapes::Holder,)> = (1..=16)
        .map(|i| {
            let x = i as f32;
            (shapes::Holder {
                head: x,
                arrays: arrays(x + 0.5),
                many: [arrays(x + 1.5), arrays(x + 2.5)],
                last: [x, 2.0 * x, 3.0 * x],
            },)
        })
        .collect();
    let (h,) = args[3];
    let cpu = shapes::rotate(h);
    assert_eq!(cpu.many[1], h.arrays);
    assert_eq!(cpu.last, h.many[0].weights);
    assert_eq!(cpu.head, h.arrays.ids[1] as f32);
    let Some(ctx) = lighting_core::gpu::test_context().expect("GPU required") else {
        return;
    };
    let gpu = ctx.eval(shapes::kernels::rotate, &args).expect("eval");
    for ((h,), g) in args.iter().zip(&gpu) {
        let c = shapes::rotate(*h);
        // One addition (exact here: small integers and halves), the rest copies.
        assert_eq!(format!("{g:?}"), format!("{c:?}"));
    }
}
