//! glam methods, constructors and constants, and std's f32 methods: their types and Rust's meaning.

use super::*;

impl FnCx<'_> {
    /// The glam item a path names: an imported name (`Vec3`, `Mat3`) or a
    /// full path (`glam::Vec3`, `lighting_core::glam::Mat3`).
    fn glam_path(&self, segs: &[String]) -> Option<Glam> {
        let last = segs.last()?;
        if segs.len() == 1 {
            self.cx.glam.get(last).cloned()
        } else if segs.iter().any(|s| s == "glam") {
            glam_item(last)
        } else {
            None
        }
    }

    /// `Vec3` (imported) or `glam::Vec3` / `lighting_core::glam::Vec3` as a path prefix.
    pub(super) fn vec_owner(&self, segs: &[String]) -> Option<u8> {
        match self.glam_path(segs)? {
            Glam::VecType(n) => Some(n),
            _ => None,
        }
    }

    /// `Mat3` (imported) or `glam::Mat3` as a path prefix.
    pub(super) fn mat_owner(&self, segs: &[String]) -> Option<u8> {
        match self.glam_path(segs)? {
            Glam::MatType(n) => Some(n),
            _ => None,
        }
    }

    /// A column of `n` lanes, `lane` set to `v` and the rest zero.
    fn axis(&self, n: u8, lane: usize, v: Expr, sp: Sp) -> Expr {
        let lanes = (0..n as usize)
            .map(|k| {
                if k == lane {
                    v.clone()
                } else {
                    self.float(0.0, sp)
                }
            })
            .collect();
        Expr {
            kind: ExprKind::Construct(Ty::Vec(n), lanes),
            ty: Ty::Vec(n),
            sp,
        }
    }

    /// `Mat3::IDENTITY`, `Mat3::ZERO`.
    pub(super) fn mat_const(&mut self, n: u8, name: &str, sp: Sp) -> Expr {
        if self.const_mode {
            return self.err(sp, MAT_CONST);
        }
        let diag = match name {
            "IDENTITY" => 1.0,
            "ZERO" => 0.0,
            _ => {
                return self.err(
                    sp,
                    format!(
                        "`Mat{n}::{name}` is not supported in a light model; use IDENTITY or ZERO"
                    ),
                )
            }
        };
        let cols = (0..n as usize)
            .map(|k| self.axis(n, k, self.float(diag, sp), sp))
            .collect();
        Expr {
            kind: ExprKind::Construct(Ty::Mat(n), cols),
            ty: Ty::Mat(n),
            sp,
        }
    }

    /// `Mat3::from_cols(a, b, c)`, `Mat3::from_diagonal(v)`, and the methods
    /// called through the type (`Mat3::transpose(m)`).
    pub(super) fn mat_call(
        &mut self,
        n: u8,
        name: &str,
        args: &syn::punctuated::Punctuated<syn::Expr, syn::token::Comma>,
        sp: Sp,
        name_sp: Sp,
    ) -> Expr {
        if self.const_mode {
            return self.err(sp, MAT_CONST);
        }
        let col = Ty::Vec(n);
        match name {
            "from_cols" => {
                if args.len() != n as usize {
                    return self.err(sp, format!("`Mat{n}::from_cols` takes {n} Vec{n} columns, {} given", args.len()));
                }
                let cols = args.iter().map(|a| self.operand(a, Some(&col))).collect();
                Expr { kind: ExprKind::Construct(Ty::Mat(n), cols), ty: Ty::Mat(n), sp }
            }
            "from_diagonal" => {
                if args.len() != 1 {
                    return self.err(sp, format!("`Mat{n}::from_diagonal` takes one Vec{n}"));
                }
                let d = self.operand(&args[0], Some(&col));
                let cols = (0..n as usize)
                    .map(|k| {
                        let lane = ["x", "y", "z", "w"][k].to_string();
                        let v = Expr { kind: ExprKind::Field(Box::new(d.clone()), lane), ty: Ty::F32, sp };
                        self.axis(n, k, v, sp)
                    })
                    .collect();
                Expr { kind: ExprKind::Construct(Ty::Mat(n), cols), ty: Ty::Mat(n), sp }
            }
            "from_cols_array" | "from_cols_array_2d" | "from_cols_slice" => self.err(
                name_sp,
                format!("`Mat{n}::{name}` is not supported in a light model (arrays of columns are not matrices in WGSL); use `Mat{n}::from_cols` with Vec{n} columns"),
            ),
            _ => {
                let mut it = args.iter();
                let Some(recv) = it.next() else {
                    return self.err(sp, format!("`Mat{n}::{name}` is not supported in a light model; supported: IDENTITY ZERO from_cols from_diagonal, and the methods {MAT_METHODS}"));
                };
                let recv = self.operand(recv, Some(&Ty::Mat(n)));
                let rest: Vec<&syn::Expr> = it.collect();
                self.method(recv, name, &rest, sp, name_sp)
            }
        }
    }

    /// `m.x_axis` ... `m.w_axis`: the column, as WGSL's `m[k]`.
    pub(super) fn mat_column(
        &mut self,
        n: u8,
        base: Expr,
        k: Option<usize>,
        what: &str,
        sp: Sp,
    ) -> Expr {
        match k {
            Some(k) if k < n as usize => Expr {
                kind: ExprKind::Index(
                    Box::new(base),
                    Box::new(Expr {
                        kind: ExprKind::Lit(Lit::Int(k as i128)),
                        ty: Ty::U32,
                        sp,
                    }),
                ),
                ty: Ty::Vec(n),
                sp,
            },
            _ => self.err(
                sp,
                format!(
                    "`Mat{n}` has no {what}; its columns are {}",
                    ["x_axis", "y_axis", "z_axis", "w_axis"][..n as usize].join(", ")
                ),
            ),
        }
    }

    pub(super) fn vec_const(&mut self, n: u8, name: &str, sp: Sp) -> Expr {
        let lanes: Option<Vec<f32>> = match name {
            "ZERO" => Some(vec![0.0; n as usize]),
            "ONE" => Some(vec![1.0; n as usize]),
            "NEG_ONE" => Some(vec![-1.0; n as usize]),
            "MAX" => Some(vec![f32::MAX; n as usize]),
            "MIN" => Some(vec![f32::MIN; n as usize]),
            _ => {
                let (neg, axis) = match name.strip_prefix("NEG_") {
                    Some(a) => (true, a),
                    None => (false, name),
                };
                let idx = match axis {
                    "X" => Some(0),
                    "Y" => Some(1),
                    "Z" if n >= 3 => Some(2),
                    "W" if n >= 4 => Some(3),
                    _ => None,
                };
                idx.map(|i| {
                    let mut v = vec![0.0f32; n as usize];
                    v[i] = if neg { -1.0 } else { 1.0 };
                    v
                })
            }
        };
        match lanes {
            Some(l) => {
                let args = l.into_iter().map(|v| self.float(v, sp)).collect();
                Expr { kind: ExprKind::Construct(Ty::Vec(n), args), ty: Ty::Vec(n), sp }
            }
            None => self.err(
                sp,
                format!("`Vec{n}::{name}` is not supported in a light model; use ZERO, ONE, NEG_ONE, MIN, MAX, X, Y, Z, W or NEG_X..."),
            ),
        }
    }

    pub(super) fn vec_ctor(
        &mut self,
        n: u8,
        args: &syn::punctuated::Punctuated<syn::Expr, syn::token::Comma>,
        sp: Sp,
    ) -> Expr {
        if args.len() != n as usize {
            return self.err(
                sp,
                format!(
                    "`Vec{n}::new` takes {n} f32 arguments, {} given",
                    args.len()
                ),
            );
        }
        let args = args
            .iter()
            .map(|a| self.operand(a, Some(&Ty::F32)))
            .collect();
        Expr {
            kind: ExprKind::Construct(Ty::Vec(n), args),
            ty: Ty::Vec(n),
            sp,
        }
    }

    pub(super) fn method_call(&mut self, m: &syn::ExprMethodCall, sp: Sp) -> Expr {
        if let Some(t) = &m.turbofish {
            return self.err(
                Sp::of(t),
                "generic arguments are not supported in a light model",
            );
        }
        self.slice_ok = m.method == "len";
        let recv = self.operand(&m.receiver, None);
        self.slice_ok = false;
        let args: Vec<&syn::Expr> = m.args.iter().collect();
        self.method(recv, &m.method.to_string(), &args, sp, Sp::of(&m.method))
    }

    pub(super) fn method(
        &mut self,
        recv: Expr,
        name: &str,
        args: &[&syn::Expr],
        sp: Sp,
        name_sp: Sp,
    ) -> Expr {
        if self.const_mode {
            return self.err(sp, "a constant in a light model can use literals, operators, other constants and glam constructors, not method calls");
        }
        let rt = self.resolve(&recv.ty);
        let arity = |s: &mut Self, n: usize| -> bool {
            if args.len() != n {
                s.errors.at(
                    sp,
                    format!(
                        "`{name}` takes {n} argument(s) besides the receiver, {} given",
                        args.len()
                    ),
                );
                false
            } else {
                true
            }
        };
        let argv = |s: &mut Self, tys: &[Ty]| -> Vec<Expr> {
            args.iter()
                .zip(tys)
                .map(|(a, t)| s.operand(a, Some(t)))
                .collect()
        };
        let builtin = |f: &'static str, mut a: Vec<Expr>, ty: Ty| {
            a.insert(0, recv.clone());
            Expr {
                kind: ExprKind::Builtin(f, a),
                ty,
                sp,
            }
        };
        match rt {
            Ty::Error => recv,
            Ty::Slice(_) if name == "len" => {
                if !arity(self, 0) {
                    return self.err(sp, "wrong number of arguments");
                }
                // `usize` on the CPU; the count of a storage binding is
                // far below 2^32 on the GPU, where it is a `u32`.
                builtin("arrayLength", vec![], Ty::U32)
            }
            Ty::F32 => {
                if let Some(w) = f32_builtin(name) {
                    if !arity(self, 0) {
                        return self.err(sp, "wrong number of arguments");
                    }
                    match name {
                        "sqrt" => self.ops.sqrt += 1,
                        "exp" | "exp2" | "ln" | "log2" => self.ops.exp_log += 1,
                        "sin" | "cos" | "tan" | "asin" | "acos" | "atan" | "sinh" | "cosh"
                        | "tanh" => self.ops.trig += 1,
                        _ => {}
                    }
                    return builtin(w, vec![], Ty::F32);
                }
                match name {
                    // Rust's values where WGSL's accuracy domain ends (zeros,
                    // infinities, negative bases): the helpers decide those
                    // on the bits and call the built-in for the rest.
                    "powf" | "atan2" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32]);
                        let h = if name == "powf" { self.ops.exp_log += 2; Helper::Powf } else { self.ops.trig += 1; Helper::Atan2 };
                        self.deps_helpers.insert(h);
                        let mut all = vec![recv];
                        all.extend(a);
                        Expr { kind: ExprKind::Helper(h, all), ty: Ty::F32, sp }
                    }
                    "min" | "max" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32]);
                        builtin(if name == "min" { "min" } else { "max" }, a, Ty::F32)
                    }
                    "clamp" | "mul_add" => {
                        if !arity(self, 2) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32, Ty::F32]);
                        if name == "mul_add" { self.ops.arith += 1; }
                        builtin(if name == "clamp" { "clamp" } else { "fma" }, a, Ty::F32)
                    }
                    "powi" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::I32]);
                        self.deps_helpers.insert(Helper::Powi);
                        self.ops.arith += 4;
                        let mut all = vec![recv];
                        all.extend(a);
                        Expr { kind: ExprKind::Helper(Helper::Powi, all), ty: Ty::F32, sp }
                    }
                    "round" | "fract" | "signum" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        let h = match name { "round" => Helper::Round, "fract" => Helper::Fract, _ => Helper::Signum };
                        self.deps_helpers.insert(h);
                        Expr { kind: ExprKind::Helper(h, vec![recv]), ty: Ty::F32, sp }
                    }
                    "recip" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        self.ops.div += 1;
                        let one = self.float(1.0, sp);
                        Expr { kind: ExprKind::Binary(BinOp::Div, Box::new(one), Box::new(recv)), ty: Ty::F32, sp }
                    }
                    "to_radians" | "to_degrees" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        // The constants of Rust's own implementation (library/core/src/num/f32.rs).
                        let k = if name == "to_radians" { std::f32::consts::PI / 180.0 } else { 57.295_78_f32 };
                        self.ops.arith += 1;
                        let k = self.float(k, sp);
                        Expr { kind: ExprKind::Binary(BinOp::Mul, Box::new(recv), Box::new(k)), ty: Ty::F32, sp }
                    }
                    "sin_cos" => self.err(name_sp, "`sin_cos` is not supported in a light model; call `sin()` and `cos()` separately"),
                    "hypot" => self.err(name_sp, "`hypot` is not supported in a light model; write `(x * x + y * y).sqrt()` or use `Vec2::length`"),
                    "log10" | "log" => self.err(name_sp, format!("`{name}` is not supported in a light model; use `log2()` (or `ln()`) and divide by the base's logarithm")),
                    "exp_m1" | "ln_1p" | "cbrt" => self.err(name_sp, format!("`{name}` is not supported in a light model (WGSL has no counterpart); write it with the supported methods")),
                    "is_nan" | "is_finite" | "is_infinite" => self.err(name_sp, format!("`{name}` is not supported in a light model: WGSL assumes finite math, so NaN and infinity tests are indeterminate on the GPU")),
                    _ => self.err(name_sp, format!("method `{name}` is not supported on f32 in a light model; supported: {F32_METHODS}")),
                }
            }
            Ty::I32 | Ty::U32 | Ty::IntVar(_) => match name {
                "min" | "max" => {
                    if !arity(self, 1) {
                        return self.err(sp, "wrong number of arguments");
                    }
                    let a = argv(self, std::slice::from_ref(&rt));
                    builtin(if name == "min" { "min" } else { "max" }, a, rt)
                }
                "clamp" => {
                    if !arity(self, 2) {
                        return self.err(sp, "wrong number of arguments");
                    }
                    let a = argv(self, &[rt.clone(), rt.clone()]);
                    builtin("clamp", a, rt)
                }
                "abs" if rt != Ty::U32 => {
                    if !arity(self, 0) {
                        return self.err(sp, "wrong number of arguments");
                    }
                    builtin("abs", vec![], rt)
                }
                _ => {
                    let n = self.tyname(&rt);
                    self.err(name_sp, format!("method `{name}` is not supported on `{n}` in a light model; supported: min max clamp abs"))
                }
            },
            Ty::Vec(n) => {
                let v = Ty::Vec(n);
                let helper = |s: &mut Self, h: Helper, mut a: Vec<Expr>, ty: Ty| {
                    s.deps_helpers.insert(h);
                    a.insert(0, recv.clone());
                    Expr {
                        kind: ExprKind::Helper(h, a),
                        ty,
                        sp,
                    }
                };
                match name {
                    "dot" | "distance" | "distance_squared" | "reflect" | "min" | "max" | "cross" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, std::slice::from_ref(&v));
                        match name {
                            "dot" => { self.ops.arith += 2 * n as u32 - 1; builtin("dot", a, Ty::F32) }
                            "distance" => { self.ops.arith += 3 * n as u32 - 1; self.ops.sqrt += 1; builtin("distance", a, Ty::F32) }
                            "distance_squared" => { self.ops.arith += 3 * n as u32 - 1; helper(self, Helper::DistanceSquared(n), a, Ty::F32) }
                            "reflect" => { self.ops.arith += 4 * n as u32; builtin("reflect", a, v) }
                            "min" => builtin("min", a, v),
                            "max" => builtin("max", a, v),
                            _ => {
                                if n != 3 { return self.err(name_sp, "`cross` is defined for Vec3 only"); }
                                self.ops.arith += 9;
                                builtin("cross", a, v)
                            }
                        }
                    }
                    "length" | "length_squared" | "normalize" | "normalize_or_zero" | "abs" | "min_element" | "max_element" | "truncate" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        match name {
                            "length" => { self.ops.arith += 2 * n as u32 - 1; self.ops.sqrt += 1; builtin("length", vec![], Ty::F32) }
                            "length_squared" => { self.ops.arith += 2 * n as u32 - 1; helper(self, Helper::LengthSquared(n), vec![], Ty::F32) }
                            "normalize" => { self.ops.arith += 3 * n as u32 - 1; self.ops.sqrt += 1; self.ops.div += 1; builtin("normalize", vec![], v) }
                            "normalize_or_zero" => { self.ops.arith += 3 * n as u32 - 1; self.ops.sqrt += 1; self.ops.div += 1; helper(self, Helper::NormalizeOrZero(n), vec![], v) }
                            "abs" => builtin("abs", vec![], v),
                            "min_element" => helper(self, Helper::MinElement(n), vec![], Ty::F32),
                            "max_element" => helper(self, Helper::MaxElement(n), vec![], Ty::F32),
                            _ => {
                                if n == 2 { return self.err(name_sp, "`truncate` is defined for Vec3 and Vec4"); }
                                let lanes = if n == 4 { "xyz" } else { "xy" };
                                Expr { kind: ExprKind::Field(Box::new(recv), lanes.to_string()), ty: Ty::Vec(n - 1), sp }
                            }
                        }
                    }
                    "clamp" => {
                        if !arity(self, 2) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[v.clone(), v.clone()]);
                        builtin("clamp", a, v)
                    }
                    "lerp" => {
                        if !arity(self, 2) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[v.clone(), Ty::F32]);
                        self.ops.arith += 3 * n as u32 + 1;
                        helper(self, Helper::Lerp(n), a, v)
                    }
                    "extend" => {
                        if n == 4 { return self.err(name_sp, "`extend` is defined for Vec2 and Vec3"); }
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32]);
                        let mut all = vec![recv];
                        all.extend(a);
                        Expr { kind: ExprKind::Construct(Ty::Vec(n + 1), all), ty: Ty::Vec(n + 1), sp }
                    }
                    // Component-wise: WGSL's built-in where its meaning is
                    // Rust's per lane, else the scalar helper in every lane.
                    "floor" | "ceil" | "trunc" | "exp" | "exp2" | "ln" | "log2" | "fract_gl" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        if matches!(name, "exp" | "exp2" | "ln" | "log2") { self.ops.exp_log += n as u32; }
                        // `fract_gl` (v - floor(v)) is WGSL's `fract`; the rest are the f32 built-ins.
                        let w = f32_builtin(name).unwrap_or("fract");
                        builtin(w, vec![], v)
                    }
                    // glam's SIMD Vec4 (SSE2, NEON, wasm) rounds halfway
                    // cases to even, as WGSL's `round` does; Vec2 and Vec3
                    // are scalar in glam: `f32::round` per lane.
                    "round" if n == 4 => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        builtin("round", vec![], v)
                    }
                    "round" | "fract" | "signum" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        let l = match name { "round" => Lane::Round, "fract" => Lane::Fract, _ => Lane::Signum };
                        helper(self, Helper::Lanes(l, n), vec![], v)
                    }
                    "powf" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32]);
                        self.ops.exp_log += 2 * n as u32;
                        helper(self, Helper::Lanes(Lane::Powf, n), a, v)
                    }
                    "recip" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        self.ops.div += n as u32;
                        let one = self.float(1.0, sp);
                        Expr { kind: ExprKind::Binary(BinOp::Div, Box::new(one), Box::new(recv)), ty: v, sp }
                    }
                    _ if is_swizzle(name, n) => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        Expr { kind: ExprKind::Field(Box::new(recv), name.to_string()), ty: Ty::Vec(name.len() as u8), sp }
                    }
                    "powi" | "sqrt" | "sin" | "cos" | "tan" => {
                        let arg = if name == "powi" { "n" } else { "" };
                        let lanes: Vec<String> = ["x", "y", "z", "w"][..n as usize].iter().map(|c| format!("v.{c}.{name}({arg})")).collect();
                        self.err(name_sp, format!("glam has no component-wise `{name}` on Vec{n}; apply the f32 method to each lane: `Vec{n}::new({})`", lanes.join(", ")))
                    }
                    _ if is_swizzle(name, 4) => self.err(name_sp, format!("`{name}` is not a swizzle of Vec{n}: its lanes are {}", ["x", "y", "z", "w"][..n as usize].join(", "))),
                    "length_recip" => self.err(name_sp, "`length_recip` is not supported in a light model; write `1.0 / v.length()`"),
                    _ => self.err(name_sp, format!("method `{name}` is not supported on Vec{n} in a light model; supported: {VEC_METHODS}")),
                }
            }
            Ty::Mat(n) => match name {
                "transpose" | "determinant" => {
                    if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                    if name == "transpose" {
                        builtin("transpose", vec![], Ty::Mat(n))
                    } else {
                        self.ops.arith += [0, 0, 3, 14, 40][n as usize];
                        builtin("determinant", vec![], Ty::F32)
                    }
                }
                "col" => {
                    if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                    // glam panics on an index past the last column, WGSL
                    // clamps it: only a literal index keeps one meaning.
                    let k = match args[0] {
                        syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Int(i), .. }) => i.base10_parse::<usize>().ok(),
                        _ => None,
                    };
                    match k {
                        Some(k) => self.mat_column(n, recv, Some(k), &format!("column {k}"), sp),
                        None => self.err(Sp::of(args[0]), format!("`col` takes an integer literal in a light model (glam panics on an index past the last column, WGSL clamps it); write `m.col(0)` ... `m.col({})`, or the fields `x_axis` ...", n - 1)),
                    }
                }
                "mul_vec2" | "mul_vec3" | "mul_vec4" | "mul_scalar" => {
                    if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                    let want = if name == "mul_scalar" { Ty::F32 } else { Ty::Vec(name.as_bytes()[7] - b'0') };
                    if want != Ty::F32 && want != Ty::Vec(n) {
                        return self.err(name_sp, format!("`{name}` is not a method of Mat{n}; use `mul_vec{n}`"));
                    }
                    let a = argv(self, std::slice::from_ref(&want));
                    let ty = self.binary_ty(BinOp::Mul, &Ty::Mat(n), &want, sp);
                    let rhs = a.into_iter().next().unwrap_or_else(|| self.float(0.0, sp));
                    Expr { kind: ExprKind::Binary(BinOp::Mul, Box::new(recv), Box::new(rhs)), ty, sp }
                }
                "inverse" => self.err(name_sp, format!("`inverse` is not supported in a light model (WGSL has no matrix inverse, and its accuracy has no WGSL bound); compute the inverse on the CPU and pass it in, e.g. a normal matrix as `model.inverse().transpose()` in a Mat{n} parameter")),
                "mul_mat2" | "mul_mat3" | "mul_mat4" | "add_mat2" | "add_mat3" | "add_mat4" | "sub_mat2" | "sub_mat3" | "sub_mat4" => {
                    let op = &name[..3];
                    self.err(name_sp, format!("`{name}` takes a reference, which a light model does not have; write the operator: `a {} b`", match op { "mul" => "*", "add" => "+", _ => "-" }))
                }
                _ => self.err(name_sp, format!("method `{name}` is not supported on Mat{n} in a light model; supported: {MAT_METHODS}")),
            },
            other => {
                let n = self.tyname(&other);
                let hint = match (&other, name) {
                    (Ty::Array(_, len), "len") => {
                        format!("; the length is fixed: write `{len}` (or a module `const`)")
                    }
                    (Ty::Array(..), _) => {
                        "; arrays support indexing `a[i]` only: loop with `for i in 0..N`"
                            .to_string()
                    }
                    (Ty::Bool, _) => {
                        "; `bool` has no methods here: use `if`, `&&`, `||` and `!`".to_string()
                    }
                    (Ty::Struct(_), _) => {
                        "; there are no `impl` blocks in a light model: call a free function of \
                         the module with the struct as a parameter"
                            .to_string()
                    }
                    _ => String::new(),
                };
                self.err(
                    name_sp,
                    format!("method `{name}` is not supported on `{n}` in a light model{hint}"),
                )
            }
        }
    }
}

pub(super) const MAT_CONST: &str = "matrix constants are not supported in a light model; write a \
     function that returns the matrix, e.g. `fn basis() -> Mat3 { Mat3::from_cols(..) }`";

/// `xy`, `zyx`, `wwww`: a glam swizzle of a vector with `n` lanes (2 to 4
/// letters of the first `n` of `xyzw`).
fn is_swizzle(name: &str, n: u8) -> bool {
    (2..=4).contains(&name.len()) && name.chars().all(|c| "xyzw"[..n as usize].contains(c))
}

/// The f32 methods whose WGSL built-in has Rust's meaning (glam's vector
/// methods of the same name apply them per lane): the WGSL name.
fn f32_builtin(name: &str) -> Option<&'static str> {
    Some(match name {
        "abs" => "abs",
        "sqrt" => "sqrt",
        "exp" => "exp",
        "exp2" => "exp2",
        "ln" => "log",
        "log2" => "log2",
        "sin" => "sin",
        "cos" => "cos",
        "tan" => "tan",
        "asin" => "asin",
        "acos" => "acos",
        "atan" => "atan",
        "sinh" => "sinh",
        "cosh" => "cosh",
        "tanh" => "tanh",
        "floor" => "floor",
        "ceil" => "ceil",
        "trunc" => "trunc",
        _ => return None,
    })
}
