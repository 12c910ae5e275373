//! glam's matrices in a light model: Rust's meaning on the GPU (products,
//! sums, transpose, determinant, columns, constructors), the f64 twin and
//! the bound twin through `parity::check`, and matrices in a light struct
//! through a uniform and a storage buffer.

use lighting_core::glam::{Mat2, Mat3, Mat4, Vec2, Vec3, Vec4};
use lighting_core::gpu::{test_context, GpuContext};
use lighting_core::parity::{self, ParityReport};
use lighting_core::{GpuStruct, GpuValue};
use lighting_tests::matrices as m;

fn gpu() -> Option<GpuContext> {
    test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
}

/// Entries of mixed sign and magnitude (1e-3 to 1e3), from a fixed sequence.
fn entries(seed: usize, n: usize) -> Vec<f32> {
    (0..n)
        .map(|k| {
            let i = seed * 31 + k * 7 + 3;
            let mag = [1.0e-3, 0.25, 1.0, 3.5, 40.0, 1.0e3][i % 6];
            let sign = if (i / 6) % 3 == 1 { -1.0 } else { 1.0 };
            sign * mag * (1.0 + (i % 11) as f32 / 16.0)
        })
        .collect()
}

fn mat2s() -> Vec<Mat2> {
    (0..48)
        .map(|s| Mat2::from_cols_slice(&entries(s, 4)))
        .collect()
}

fn mat3s() -> Vec<Mat3> {
    let mut v: Vec<Mat3> = (0..48)
        .map(|s| Mat3::from_cols_slice(&entries(s, 9)))
        .collect();
    // Nearly singular: the determinant cancels to a few ULP of its terms.
    v.push(Mat3::from_cols(
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::new(4.0, 5.0, 6.0),
        Vec3::new(7.0, 8.0, 9.000_001),
    ));
    v.push(Mat3::IDENTITY);
    v
}

fn mat4s() -> Vec<Mat4> {
    let mut v: Vec<Mat4> = (0..48)
        .map(|s| Mat4::from_cols_slice(&entries(s, 16)))
        .collect();
    // A light-space transform: a look-at view and a perspective projection.
    v.push(
        Mat4::perspective_rh(0.8, 1.5, 0.1, 100.0)
            * Mat4::look_at_rh(Vec3::new(3.0, 4.0, 5.0), Vec3::ZERO, Vec3::Y),
    );
    v
}

fn vecs<const N: usize>(seed: usize) -> [f32; N] {
    let e = entries(seed + 100, N);
    std::array::from_fn(|i| e[i])
}

fn held(r: ParityReport) -> ParityReport {
    r.assert_within_bounds();
    assert!(r.bounded > 0, "{r}");
    r
}

#[test]
fn the_cpu_functions_are_glams_operations() {
    for (i, a) in mat3s().into_iter().enumerate() {
        let b = mat3s()[(i + 5) % 50];
        assert_eq!(m::mat3_mat(a, b), a * b);
        assert_eq!(m::mat3_scaled(a, 2.5), a * 2.5 - 2.5 * a.transpose());
        assert_eq!(m::det3(a).to_bits(), a.determinant().to_bits());
    }
    let a = mat4s()[3];
    assert_eq!(m::mat4_sum(a, a), a + a - Mat4::IDENTITY - a);
    assert_eq!(
        m::columns(a),
        a.x_axis + a.y_axis * 2.0 + a.z_axis - a.w_axis
    );
    let (x, y, z) = (Vec3::X, Vec3::Y, Vec3::new(1.0, 2.0, 3.0));
    let mut want = Mat3::from_cols(x, y + Vec3::X, Vec3::new(1.0, 2.0, 2.0));
    want *= Mat3::from_diagonal(Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(m::built(x, y, z), want);
    // The f64 twin is the same code on glam's f64 matrices.
    let d = a.as_dmat4();
    assert_eq!(m::f64::det4(d), d.determinant());
    assert_eq!(m::f64::transpose4(d), d.transpose());
}

#[test]
fn exact_operations_agree_bit_for_bit() {
    let Some(ctx) = gpu() else { return };
    let args: Vec<(Mat4,)> = mat4s().into_iter().map(|x| (x,)).collect();
    let got = ctx.eval(m::kernels::transpose4, &args).unwrap();
    for (g, (a,)) in got.iter().zip(&args) {
        assert_eq!(
            g.to_cols_array().map(f32::to_bits),
            a.transpose().to_cols_array().map(f32::to_bits)
        );
    }
    held(parity::check(&ctx, m::kernels::transpose4, &args).unwrap());
}

#[test]
fn products_sums_and_determinants_hold_their_bounds() {
    let Some(ctx) = gpu() else { return };
    let (m2, m3, m4) = (mat2s(), mat3s(), mat4s());
    let v2: Vec<(Mat2, Vec2)> = m2
        .iter()
        .enumerate()
        .map(|(i, &a)| (a, Vec2::from_array(vecs(i))))
        .collect();
    let v3: Vec<(Mat3, Vec3)> = m3
        .iter()
        .enumerate()
        .map(|(i, &a)| (a, Vec3::from_array(vecs(i))))
        .collect();
    let v4: Vec<(Mat4, Vec4)> = m4
        .iter()
        .enumerate()
        .map(|(i, &a)| (a, Vec4::from_array(vecs(i))))
        .collect();
    let pairs3: Vec<(Mat3, Mat3)> = (0..m3.len())
        .map(|i| (m3[i], m3[(i + 7) % m3.len()]))
        .collect();
    let pairs4: Vec<(Mat4, Mat4)> = (0..m4.len())
        .map(|i| (m4[i], m4[(i + 7) % m4.len()]))
        .collect();
    let pairs2: Vec<(Mat2, Mat2)> = (0..m2.len())
        .map(|i| (m2[i], m2[(i + 7) % m2.len()]))
        .collect();
    let scaled: Vec<(Mat3, f32)> = m3.iter().map(|&a| (a, 0.375)).collect();
    let one2: Vec<(Mat2,)> = m2.iter().map(|&a| (a,)).collect();
    let one3: Vec<(Mat3,)> = m3.iter().map(|&a| (a,)).collect();
    let one4: Vec<(Mat4,)> = m4.iter().map(|&a| (a,)).collect();
    let cols: Vec<(Vec3, Vec3, Vec3)> = m3.iter().map(|a| (a.x_axis, a.y_axis, a.z_axis)).collect();
    let reports = [
        held(parity::check(&ctx, m::kernels::mat2_vec, &v2).unwrap()),
        held(parity::check(&ctx, m::kernels::mat3_vec, &v3).unwrap()),
        held(parity::check(&ctx, m::kernels::mat4_vec, &v4).unwrap()),
        held(parity::check(&ctx, m::kernels::mat2_mat, &pairs2).unwrap()),
        held(parity::check(&ctx, m::kernels::mat3_mat, &pairs3).unwrap()),
        held(parity::check(&ctx, m::kernels::mat4_mat, &pairs4).unwrap()),
        held(parity::check(&ctx, m::kernels::mat3_scaled, &scaled).unwrap()),
        held(parity::check(&ctx, m::kernels::mat4_sum, &pairs4).unwrap()),
        held(parity::check(&ctx, m::kernels::det2, &one2).unwrap()),
        held(parity::check(&ctx, m::kernels::det3, &one3).unwrap()),
        held(parity::check(&ctx, m::kernels::det4, &one4).unwrap()),
        held(parity::check(&ctx, m::kernels::columns, &one4).unwrap()),
        held(parity::check(&ctx, m::kernels::built, &cols).unwrap()),
    ];
    for r in &reports {
        println!("{r}");
    }
    // The determinants: every input held to a bound (entries from 1e-3 to
    // 1e3 keep every partial product normal).
    for r in &reports[8..11] {
        assert_eq!(r.bounded, r.inputs, "{r}");
    }
}

fn transformed(x: f32) -> m::Transformed {
    let c = |k: f32| Vec4::new(k, k + 0.5, -k, 2.0 * k);
    m::Transformed {
        scale: x,
        normal_matrix: Mat3::from_cols(
            Vec3::new(x, 0.5, 0.25),
            Vec3::new(-0.5, x + 1.0, 0.0),
            Vec3::new(0.125, 0.0, 2.0 * x),
        ),
        rotation: Mat2::from_angle(0.1 * x),
        light_space: Mat4::from_cols(c(x), c(x + 1.0), c(x + 2.0), c(x + 3.0)),
        tint: Vec3::new(0.1, 0.2, 0.3) * x,
        cascades: [
            Mat4::from_scale(Vec3::splat(x)),
            Mat4::from_cols(c(-x), c(x * 0.5), c(1.0), c(x)),
        ],
    }
}

#[test]
fn matrices_in_a_light_struct_have_wgsls_layout() {
    use std::mem::{offset_of, size_of};
    // WGSL: mat3x3 is three vec3 columns 16 bytes apart (48 bytes, align 16);
    // mat2x2 16 bytes, align 8; mat4x4 64 bytes; arrays of mat4x4 stride 64.
    assert_eq!(offset_of!(m::gpu::Transformed, normal_matrix), 16);
    assert_eq!(offset_of!(m::gpu::Transformed, rotation), 64);
    assert_eq!(offset_of!(m::gpu::Transformed, light_space), 80);
    assert_eq!(offset_of!(m::gpu::Transformed, tint), 144);
    assert_eq!(offset_of!(m::gpu::Transformed, cascades), 160);
    assert_eq!(size_of::<m::gpu::Transformed>(), 288);
    let values: [m::Transformed; 4] = std::array::from_fn(|i| transformed(i as f32 + 1.0));
    for v in &values {
        let mut w = Vec::new();
        v.write_words(&mut w);
        assert_eq!(w.len(), 72);
        assert_eq!(m::Transformed::read_words(&w), *v);
        // The Mat3's padding lanes are zero, its columns at words 4, 8, 12.
        assert_eq!(w[4 + 3], 0);
        assert_eq!(f32::from_bits(w[8 + 1]), v.normal_matrix.y_axis.y);
    }
    let Some(ctx) = gpu() else { return };
    if ctx.adapter_info().backend == lighting_core::wgpu::Backend::Gl {
        // wgpu's GL back end hands the driver GLSL, whose std140 puts a
        // Mat2's columns 16 bytes apart: refused before it is built, never
        // read from the wrong bytes.
        let r = ctx.round_trip(&values);
        assert!(
            matches!(&r, Err(lighting_core::gpu::GpuError::Layout(e)) if e.place.contains("rotation")),
            "{r:?}"
        );
        return;
    }
    let (uniform, storage) = ctx.round_trip(&values).expect("round trip");
    let mut expected = Vec::new();
    for v in &values {
        v.write_words(&mut expected);
    }
    assert_eq!(
        uniform,
        expected,
        "uniform layout on {}",
        ctx.adapter_name()
    );
    assert_eq!(
        storage,
        expected,
        "storage layout on {}",
        ctx.adapter_name()
    );
    assert!(m::WGSL.contains("normal_matrix: mat3x3<f32>"));
    assert_eq!(<m::Transformed as GpuStruct>::WGSL_NAME, "Transformed");
}

#[test]
fn a_light_transformed_by_matrices_from_a_struct_holds_its_bound() {
    let Some(ctx) = gpu() else { return };
    let args: Vec<(m::Transformed, Vec3, Vec3)> = (0..64)
        .map(|i| {
            let x = 0.25 + i as f32 * 0.125;
            (
                transformed(x),
                Vec3::new(x, 1.0 - x, 0.5 * x),
                Vec3::new(0.3, 1.0, -0.2 * x),
            )
        })
        .collect();
    // Every input held to its derived bound: a matrix read from the buffer
    // other than the one the CPU used (transposed, shifted) is outside it.
    let r = held(parity::check(&ctx, m::kernels::transformed, &args).unwrap());
    assert_eq!(r.bounded, args.len(), "{r}");
}
