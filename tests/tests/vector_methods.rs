//! glam's component-wise vector methods and swizzles: Rust's meaning on the
//! CPU (each lane is the f32 method), the same on the GPU (bit for bit where
//! WGSL's operation is exact, within the derived bound elsewhere), and the
//! f64 twin and the bound twin through `parity::check`.

use lighting_core::glam::{Vec2, Vec3, Vec3Swizzles, Vec4, Vec4Swizzles};
use lighting_core::gpu::{test_context, GpuContext};
use lighting_core::parity;
use lighting_tests::vector_methods as m;

fn gpu() -> Option<GpuContext> {
    test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
}

/// Halfway cases, signed values, a value just under one half, integers past
/// 2^23 and small magnitudes: where `round`, `fract`, `trunc` and `signum`
/// differ from their WGSL namesakes.
const S: [f32; 16] = [
    -2.5,
    -1.5,
    -0.75,
    -0.5,
    -0.25,
    0.0,
    0.25,
    0.5,
    0.499_999_97,
    1.5,
    2.5,
    3.7,
    100.25,
    8_388_609.0,
    1e-3,
    -7.0,
];

fn vec4s() -> Vec<Vec4> {
    (0..S.len() * 4)
        .map(|i| {
            let n = S.len();
            Vec4::new(
                S[i % n],
                S[(i / 2 + 3) % n],
                S[(i * 3 + 7) % n],
                S[(i * 5 + 1) % n],
            )
        })
        .collect()
}

fn vec3s() -> Vec<Vec3> {
    vec4s().into_iter().map(|v| v.truncate()).collect()
}

fn vec2s() -> Vec<Vec2> {
    vec3s().into_iter().map(|v| v.truncate()).collect()
}

fn positive3() -> Vec<Vec3> {
    vec3s()
        .into_iter()
        .map(|v| v.abs() + Vec3::splat(1e-3))
        .collect()
}

macro_rules! lanes_eq {
    ($v:expr, $f:ident, [$($c:ident),*]) => {{
        let v = $v;
        [$(v.$c.$f()),*]
    }};
}

/// Each lane of glam's method is the f32 method, the meaning the GPU helpers
/// implement, except SIMD `Vec4::round`, which rounds halfway cases to even.
#[test]
fn each_lane_is_the_f32_method_on_the_cpu() {
    for v in vec4s() {
        // SIMD glam's Vec4 rounds halfway cases to even (WGSL's `round`),
        // up to the sign of a zero (compared as values): SSE2's build, which
        // this workspace's glam is on x86_64 (CI checks that nothing turns
        // on its `scalar-math`); a scalar build rounds them away from zero.
        let (even, away) = (
            lanes_eq!(v, round_ties_even, [x, y, z, w]),
            lanes_eq!(v, round, [x, y, z, w]),
        );
        let got = m::round4(v).to_array();
        if cfg!(target_feature = "sse2") {
            assert_eq!(got, even, "{v}");
        } else {
            assert!(
                (0..4).all(|i| got[i] == even[i] || got[i] == away[i]),
                "{v}"
            );
        }
        assert_eq!(m::floor4(v).to_array(), lanes_eq!(v, floor, [x, y, z, w]));
        assert_eq!(
            m::signum4(v).to_array().map(f32::to_bits),
            lanes_eq!(v, signum, [x, y, z, w]).map(f32::to_bits),
            "{v}"
        );
        assert_eq!(
            m::recip4(v).to_array().map(f32::to_bits),
            lanes_eq!(v, recip, [x, y, z, w]).map(f32::to_bits),
            "{v}"
        );
        let t = v.truncate();
        assert_eq!(
            m::fract3(t).to_array().map(f32::to_bits),
            lanes_eq!(t, fract, [x, y, z]).map(f32::to_bits),
            "{t}"
        );
        assert_eq!(
            m::fract_gl3(t).to_array(),
            [t.x - t.x.floor(), t.y - t.y.floor(), t.z - t.z.floor()]
        );
        assert_eq!(m::ceil3(t).to_array(), lanes_eq!(t, ceil, [x, y, z]));
        assert_eq!(m::swizzle3(t), Vec2::new(t.x - t.z, t.z - t.y));
    }
    assert_eq!(
        m::round3(Vec3::new(0.5, -0.5, 2.5)),
        Vec3::new(1.0, -1.0, 3.0)
    );
    assert_eq!(m::signum2(Vec2::new(0.0, -0.0)), Vec2::new(1.0, -1.0));
    assert_eq!(
        m::swizzle4(Vec4::new(1.0, 2.0, 3.0, 4.0)),
        Vec4::new(
            4.0 + 2.0 + 3.0,
            3.0 + 2.0 + 1.0,
            2.0 + 4.0 + 2.0,
            1.0 + 4.0 + 4.0
        )
    );
    assert_eq!(
        m::swizzle2(Vec2::new(1.0, 2.0)),
        Vec4::new(2.0 + 2.0, 1.0 + 2.0, 2.0 + 2.0, 1.0 + 2.0)
    );
}

/// WGSL's `floor`, `ceil`, `trunc`, the helpers for `round`, `fract` and
/// `signum`, and swizzles are exact: the GPU gives the CPU's bits.
#[test]
fn exact_methods_and_swizzles_agree_bit_for_bit() {
    let Some(ctx) = gpu() else { return };
    let a4: Vec<(Vec4,)> = vec4s().into_iter().map(|v| (v,)).collect();
    let a3: Vec<(Vec3,)> = vec3s().into_iter().map(|v| (v,)).collect();
    let a2: Vec<(Vec2,)> = vec2s().into_iter().map(|v| (v,)).collect();
    macro_rules! exact {
        ($k:ident, $args:expr) => {{
            let gpu = ctx.eval(m::kernels::$k, $args).unwrap();
            let cpu: Vec<_> = $args.iter().map(|a| m::$k(a.0)).collect();
            // Bits, with the two zeros equal: SSE2 glam's Vec4 rounding
            // loses the sign of a zero result, and WGSL may too.
            let z = |v: &[f32]| {
                v.iter()
                    .map(|&x| if x == 0.0 { 0 } else { x.to_bits() })
                    .collect::<Vec<u32>>()
            };
            assert_eq!(
                z(&gpu.iter().flat_map(|v| v.to_array()).collect::<Vec<f32>>()),
                z(&cpu.iter().flat_map(|v| v.to_array()).collect::<Vec<f32>>()),
                "{} on {}",
                stringify!($k),
                ctx.adapter_name()
            );
            parity::check(&ctx, m::kernels::$k, $args)
                .unwrap()
                .assert_within_bounds();
        }};
    }
    exact!(floor4, &a4);
    exact!(ceil3, &a3);
    exact!(trunc2, &a2);
    exact!(round3, &a3);
    exact!(round4, &a4);
    exact!(fract3, &a3);
    exact!(signum4, &a4);
    exact!(signum2, &a2);
    exact!(swizzle4, &a4);
    exact!(swizzle3, &a3);
    exact!(swizzle2, &a2);
    // A halfway lane of Vec4::round depends on how glam was built: ambiguous.
    let halfway = parity::check(
        &ctx,
        m::kernels::round4,
        &[
            (Vec4::new(0.5, 1.0, -2.0, 3.0),),
            (Vec4::new(0.25, 1.0, -2.0, 3.0),),
        ],
    )
    .unwrap();
    assert_eq!((halfway.ambiguous, halfway.bounded), (1, 1), "{halfway}");
}

/// The rounded methods: within the bounds derived from WGSL's accuracy
/// rules, each input held to a bound or said to be outside one.
#[test]
fn rounded_methods_hold_their_bounds() {
    let Some(ctx) = gpu() else { return };
    let a4: Vec<(Vec4,)> = vec4s().into_iter().map(|v| (v,)).collect();
    let a3: Vec<(Vec3,)> = vec3s().into_iter().map(|v| (v,)).collect();
    let p3: Vec<(Vec3,)> = positive3().into_iter().map(|v| (v,)).collect();
    let small3: Vec<(Vec3,)> = vec3s()
        .into_iter()
        .map(|v| (v.clamp(Vec3::splat(-20.0), Vec3::splat(20.0)),))
        .collect();
    let mut reports = vec![
        parity::check(&ctx, m::kernels::recip3, &a3).unwrap(),
        parity::check(&ctx, m::kernels::recip4, &a4).unwrap(),
        parity::check(&ctx, m::kernels::fract_gl3, &a3).unwrap(),
        parity::check(&ctx, m::kernels::exp3, &small3).unwrap(),
        parity::check(
            &ctx,
            m::kernels::exp2_4,
            &a4.iter()
                .map(|a| (a.0.clamp(Vec4::splat(-20.0), Vec4::splat(20.0)),))
                .collect::<Vec<_>>(),
        )
        .unwrap(),
        parity::check(&ctx, m::kernels::ln3, &p3).unwrap(),
        parity::check(&ctx, m::kernels::log2_3, &p3).unwrap(),
        parity::check(&ctx, m::kernels::gamma, &p3).unwrap(),
        parity::check(
            &ctx,
            m::kernels::abs_min_max_clamp,
            &a3.iter().map(|a| (a.0, a.0.zxy())).collect::<Vec<_>>(),
        )
        .unwrap(),
        parity::check(
            &ctx,
            m::kernels::lerp4,
            &a4.iter()
                .enumerate()
                .map(|(i, a)| (a.0, a.0.wzyx(), S[i % S.len()].clamp(-1.0, 2.0)))
                .collect::<Vec<_>>(),
        )
        .unwrap(),
        parity::check(
            &ctx,
            m::kernels::ground_distance,
            &a3.iter().map(|a| (a.0, a.0.yzx())).collect::<Vec<_>>(),
        )
        .unwrap(),
    ];
    for n in [0.5f32, 2.0, 2.2, -1.5, 3.0] {
        reports.push(
            parity::check(
                &ctx,
                m::kernels::powf3,
                &p3.iter().map(|a| (a.0, n)).collect::<Vec<_>>(),
            )
            .unwrap(),
        );
        reports.push(
            parity::check(
                &ctx,
                m::kernels::powf4,
                &p3.iter().map(|a| (a.0.extend(1.5), n)).collect::<Vec<_>>(),
            )
            .unwrap(),
        );
    }
    for r in &reports {
        println!("{r}");
        r.assert_within_bounds();
        assert!(
            r.bounded > 0,
            "no input of {} was held to a bound: {r}",
            r.kernel
        );
    }
}

/// `Vec3::powf` keeps `f32::powf`'s values at zeros, infinities, one and
/// negative bases in every lane, where WGSL's `pow` is undefined.
#[test]
fn vector_powf_keeps_rusts_special_values() {
    let inf = f32::INFINITY;
    let vals = [
        0.0f32, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, 3.0, inf, -inf,
    ];
    let mut args = Vec::new();
    for (i, &a) in vals.iter().enumerate() {
        for &n in &vals {
            args.push((
                Vec3::new(a, vals[(i + 1) % vals.len()], vals[(i + 5) % vals.len()]),
                n,
            ));
        }
    }
    let cpu: Vec<Vec3> = args.iter().map(|&(v, n)| m::powf3(v, n)).collect();
    for (&(v, n), c) in args.iter().zip(&cpu) {
        assert_eq!(
            c.to_array().map(f32::to_bits),
            [v.x.powf(n), v.y.powf(n), v.z.powf(n)].map(f32::to_bits)
        );
    }
    let Some(ctx) = gpu() else { return };
    let gpu = ctx.eval(m::kernels::powf3, &args).unwrap();
    for ((&(v, n), c), g) in args.iter().zip(&cpu).zip(&gpu) {
        for l in 0..3 {
            let (a, cl, gl) = (v[l], c[l], g[l]);
            let exact = a == 0.0
                || n == 0.0
                || a == 1.0
                || a.is_infinite()
                || n.is_infinite()
                || (a < 0.0 && n.fract() != 0.0);
            if exact {
                assert!(
                    cl.to_bits() == gl.to_bits() || (cl.is_nan() && gl.is_nan()),
                    "powf({a}, {n}): CPU {cl}, GPU {gl}"
                );
            }
        }
    }
}
