use lighting_core::light_model;

// 64 nested `for` loops: two WGSL braces each (the loop's block, which
// holds the range's end, and its body), 129 with the function's body, past
// WGSL's 127. The front end says so, not naga.
#[light_model]
mod m {
    #[allow(unused_variables)]
    pub fn deep(x: u32) -> u32 {
        let mut s = x;
        for i63 in 0..2u32 { for i62 in 0..2u32 { for i61 in 0..2u32 { for i60 in 0..2u32 { for i59 in 0..2u32 { for i58 in 0..2u32 { for i57 in 0..2u32 { for i56 in 0..2u32 { for i55 in 0..2u32 { for i54 in 0..2u32 { for i53 in 0..2u32 { for i52 in 0..2u32 { for i51 in 0..2u32 { for i50 in 0..2u32 { for i49 in 0..2u32 { for i48 in 0..2u32 { for i47 in 0..2u32 { for i46 in 0..2u32 { for i45 in 0..2u32 { for i44 in 0..2u32 { for i43 in 0..2u32 { for i42 in 0..2u32 { for i41 in 0..2u32 { for i40 in 0..2u32 { for i39 in 0..2u32 { for i38 in 0..2u32 { for i37 in 0..2u32 { for i36 in 0..2u32 { for i35 in 0..2u32 { for i34 in 0..2u32 { for i33 in 0..2u32 { for i32 in 0..2u32 { for i31 in 0..2u32 { for i30 in 0..2u32 { for i29 in 0..2u32 { for i28 in 0..2u32 { for i27 in 0..2u32 { for i26 in 0..2u32 { for i25 in 0..2u32 { for i24 in 0..2u32 { for i23 in 0..2u32 { for i22 in 0..2u32 { for i21 in 0..2u32 { for i20 in 0..2u32 { for i19 in 0..2u32 { for i18 in 0..2u32 { for i17 in 0..2u32 { for i16 in 0..2u32 { for i15 in 0..2u32 { for i14 in 0..2u32 { for i13 in 0..2u32 { for i12 in 0..2u32 { for i11 in 0..2u32 { for i10 in 0..2u32 { for i9 in 0..2u32 { for i8 in 0..2u32 { for i7 in 0..2u32 { for i6 in 0..2u32 { for i5 in 0..2u32 { for i4 in 0..2u32 { for i3 in 0..2u32 { for i2 in 0..2u32 { for i1 in 0..2u32 { for i0 in 0..2u32 { s += 1; } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } }
        s
    }
}

fn main() {}
