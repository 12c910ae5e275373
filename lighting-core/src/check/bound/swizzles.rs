//! glam's swizzles on the bounded vectors (`v.xz()`, `v.zyx()`): lane copies,
//! no rounding. Written out as glam writes its own, one method per swizzle.

use super::{BVec2, BVec3, BVec4};

impl BVec2 {
    #[inline]
    pub fn xx(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.x,
        }
    }
    #[inline]
    pub fn xy(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.y,
        }
    }
    #[inline]
    pub fn yx(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.x,
        }
    }
    #[inline]
    pub fn yy(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.y,
        }
    }
    #[inline]
    pub fn xxx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn xxy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn xyx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn xyy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn yxx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn yxy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn yyx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn yyy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn xxxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xxyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn xyxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xyxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xyyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xyyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn yyxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn yyxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn yyyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn yyyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
}

impl BVec3 {
    #[inline]
    pub fn xx(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.x,
        }
    }
    #[inline]
    pub fn xy(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.y,
        }
    }
    #[inline]
    pub fn xz(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.z,
        }
    }
    #[inline]
    pub fn yx(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.x,
        }
    }
    #[inline]
    pub fn yy(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.y,
        }
    }
    #[inline]
    pub fn yz(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.z,
        }
    }
    #[inline]
    pub fn zx(self) -> BVec2 {
        BVec2 {
            x: self.z,
            y: self.x,
        }
    }
    #[inline]
    pub fn zy(self) -> BVec2 {
        BVec2 {
            x: self.z,
            y: self.y,
        }
    }
    #[inline]
    pub fn zz(self) -> BVec2 {
        BVec2 {
            x: self.z,
            y: self.z,
        }
    }
    #[inline]
    pub fn xxx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn xxy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn xxz(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.z,
        }
    }
    #[inline]
    pub fn xyx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn xyy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn xyz(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.z,
        }
    }
    #[inline]
    pub fn xzx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.z,
            z: self.x,
        }
    }
    #[inline]
    pub fn xzy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.z,
            z: self.y,
        }
    }
    #[inline]
    pub fn xzz(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.z,
            z: self.z,
        }
    }
    #[inline]
    pub fn yxx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn yxy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn yxz(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.z,
        }
    }
    #[inline]
    pub fn yyx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn yyy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn yyz(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.z,
        }
    }
    #[inline]
    pub fn yzx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.z,
            z: self.x,
        }
    }
    #[inline]
    pub fn yzy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.z,
            z: self.y,
        }
    }
    #[inline]
    pub fn yzz(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.z,
            z: self.z,
        }
    }
    #[inline]
    pub fn zxx(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn zxy(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn zxz(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.x,
            z: self.z,
        }
    }
    #[inline]
    pub fn zyx(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn zyy(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn zyz(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.y,
            z: self.z,
        }
    }
    #[inline]
    pub fn zzx(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.z,
            z: self.x,
        }
    }
    #[inline]
    pub fn zzy(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.z,
            z: self.y,
        }
    }
    #[inline]
    pub fn zzz(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.z,
            z: self.z,
        }
    }
    #[inline]
    pub fn xxxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xxxz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn xxyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn xxyz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn xxzx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxzy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn xxzz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn xyxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xyxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xyxz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn xyyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xyyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn xyyz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn xyzx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn xyzy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn xyzz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn xzxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xzxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xzxz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn xzyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xzyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn xzyz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn xzzx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn xzzy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn xzzz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn yxxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxxz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn yxyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxyz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn yxzx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxzy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxzz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn yyxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn yyxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn yyxz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn yyyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn yyyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn yyyz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn yyzx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn yyzy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn yyzz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn yzxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn yzxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn yzxz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn yzyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn yzyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn yzyz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn yzzx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn yzzy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn yzzz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn zxxx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn zxxy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn zxxz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn zxyx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn zxyy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn zxyz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn zxzx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn zxzy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn zxzz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn zyxx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn zyxy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn zyxz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn zyyx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn zyyy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn zyyz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn zyzx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn zyzy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn zyzz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn zzxx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn zzxy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn zzxz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn zzyx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn zzyy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn zzyz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn zzzx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn zzzy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn zzzz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.z,
            w: self.z,
        }
    }
}

impl BVec4 {
    #[inline]
    pub fn xx(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.x,
        }
    }
    #[inline]
    pub fn xy(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.y,
        }
    }
    #[inline]
    pub fn xz(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.z,
        }
    }
    #[inline]
    pub fn xw(self) -> BVec2 {
        BVec2 {
            x: self.x,
            y: self.w,
        }
    }
    #[inline]
    pub fn yx(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.x,
        }
    }
    #[inline]
    pub fn yy(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.y,
        }
    }
    #[inline]
    pub fn yz(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.z,
        }
    }
    #[inline]
    pub fn yw(self) -> BVec2 {
        BVec2 {
            x: self.y,
            y: self.w,
        }
    }
    #[inline]
    pub fn zx(self) -> BVec2 {
        BVec2 {
            x: self.z,
            y: self.x,
        }
    }
    #[inline]
    pub fn zy(self) -> BVec2 {
        BVec2 {
            x: self.z,
            y: self.y,
        }
    }
    #[inline]
    pub fn zz(self) -> BVec2 {
        BVec2 {
            x: self.z,
            y: self.z,
        }
    }
    #[inline]
    pub fn zw(self) -> BVec2 {
        BVec2 {
            x: self.z,
            y: self.w,
        }
    }
    #[inline]
    pub fn wx(self) -> BVec2 {
        BVec2 {
            x: self.w,
            y: self.x,
        }
    }
    #[inline]
    pub fn wy(self) -> BVec2 {
        BVec2 {
            x: self.w,
            y: self.y,
        }
    }
    #[inline]
    pub fn wz(self) -> BVec2 {
        BVec2 {
            x: self.w,
            y: self.z,
        }
    }
    #[inline]
    pub fn ww(self) -> BVec2 {
        BVec2 {
            x: self.w,
            y: self.w,
        }
    }
    #[inline]
    pub fn xxx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn xxy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn xxz(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.z,
        }
    }
    #[inline]
    pub fn xxw(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.x,
            z: self.w,
        }
    }
    #[inline]
    pub fn xyx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn xyy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn xyz(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.z,
        }
    }
    #[inline]
    pub fn xyw(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.y,
            z: self.w,
        }
    }
    #[inline]
    pub fn xzx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.z,
            z: self.x,
        }
    }
    #[inline]
    pub fn xzy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.z,
            z: self.y,
        }
    }
    #[inline]
    pub fn xzz(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.z,
            z: self.z,
        }
    }
    #[inline]
    pub fn xzw(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.z,
            z: self.w,
        }
    }
    #[inline]
    pub fn xwx(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.w,
            z: self.x,
        }
    }
    #[inline]
    pub fn xwy(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.w,
            z: self.y,
        }
    }
    #[inline]
    pub fn xwz(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.w,
            z: self.z,
        }
    }
    #[inline]
    pub fn xww(self) -> BVec3 {
        BVec3 {
            x: self.x,
            y: self.w,
            z: self.w,
        }
    }
    #[inline]
    pub fn yxx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn yxy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn yxz(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.z,
        }
    }
    #[inline]
    pub fn yxw(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.x,
            z: self.w,
        }
    }
    #[inline]
    pub fn yyx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn yyy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn yyz(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.z,
        }
    }
    #[inline]
    pub fn yyw(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.y,
            z: self.w,
        }
    }
    #[inline]
    pub fn yzx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.z,
            z: self.x,
        }
    }
    #[inline]
    pub fn yzy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.z,
            z: self.y,
        }
    }
    #[inline]
    pub fn yzz(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.z,
            z: self.z,
        }
    }
    #[inline]
    pub fn yzw(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.z,
            z: self.w,
        }
    }
    #[inline]
    pub fn ywx(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.w,
            z: self.x,
        }
    }
    #[inline]
    pub fn ywy(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.w,
            z: self.y,
        }
    }
    #[inline]
    pub fn ywz(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.w,
            z: self.z,
        }
    }
    #[inline]
    pub fn yww(self) -> BVec3 {
        BVec3 {
            x: self.y,
            y: self.w,
            z: self.w,
        }
    }
    #[inline]
    pub fn zxx(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn zxy(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn zxz(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.x,
            z: self.z,
        }
    }
    #[inline]
    pub fn zxw(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.x,
            z: self.w,
        }
    }
    #[inline]
    pub fn zyx(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn zyy(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn zyz(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.y,
            z: self.z,
        }
    }
    #[inline]
    pub fn zyw(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.y,
            z: self.w,
        }
    }
    #[inline]
    pub fn zzx(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.z,
            z: self.x,
        }
    }
    #[inline]
    pub fn zzy(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.z,
            z: self.y,
        }
    }
    #[inline]
    pub fn zzz(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.z,
            z: self.z,
        }
    }
    #[inline]
    pub fn zzw(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.z,
            z: self.w,
        }
    }
    #[inline]
    pub fn zwx(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.w,
            z: self.x,
        }
    }
    #[inline]
    pub fn zwy(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.w,
            z: self.y,
        }
    }
    #[inline]
    pub fn zwz(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.w,
            z: self.z,
        }
    }
    #[inline]
    pub fn zww(self) -> BVec3 {
        BVec3 {
            x: self.z,
            y: self.w,
            z: self.w,
        }
    }
    #[inline]
    pub fn wxx(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.x,
            z: self.x,
        }
    }
    #[inline]
    pub fn wxy(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.x,
            z: self.y,
        }
    }
    #[inline]
    pub fn wxz(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.x,
            z: self.z,
        }
    }
    #[inline]
    pub fn wxw(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.x,
            z: self.w,
        }
    }
    #[inline]
    pub fn wyx(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.y,
            z: self.x,
        }
    }
    #[inline]
    pub fn wyy(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.y,
            z: self.y,
        }
    }
    #[inline]
    pub fn wyz(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.y,
            z: self.z,
        }
    }
    #[inline]
    pub fn wyw(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.y,
            z: self.w,
        }
    }
    #[inline]
    pub fn wzx(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.z,
            z: self.x,
        }
    }
    #[inline]
    pub fn wzy(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.z,
            z: self.y,
        }
    }
    #[inline]
    pub fn wzz(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.z,
            z: self.z,
        }
    }
    #[inline]
    pub fn wzw(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.z,
            z: self.w,
        }
    }
    #[inline]
    pub fn wwx(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.w,
            z: self.x,
        }
    }
    #[inline]
    pub fn wwy(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.w,
            z: self.y,
        }
    }
    #[inline]
    pub fn wwz(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.w,
            z: self.z,
        }
    }
    #[inline]
    pub fn www(self) -> BVec3 {
        BVec3 {
            x: self.w,
            y: self.w,
            z: self.w,
        }
    }
    #[inline]
    pub fn xxxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xxxz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn xxxw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn xxyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn xxyz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn xxyw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn xxzx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxzy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn xxzz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn xxzw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn xxwx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn xxwy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn xxwz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn xxww(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.x,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn xyxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xyxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xyxz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn xyxw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn xyyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xyyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn xyyz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn xyyw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn xyzx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn xyzy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn xyzz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn xyzw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn xywx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn xywy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn xywz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn xyww(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.y,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn xzxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xzxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xzxz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn xzxw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn xzyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xzyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn xzyz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn xzyw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn xzzx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn xzzy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn xzzz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn xzzw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn xzwx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn xzwy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn xzwz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn xzww(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.z,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn xwxx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn xwxy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn xwxz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn xwxw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn xwyx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn xwyy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn xwyz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn xwyw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn xwzx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn xwzy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn xwzz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn xwzw(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn xwwx(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn xwwy(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn xwwz(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn xwww(self) -> BVec4 {
        BVec4 {
            x: self.x,
            y: self.w,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn yxxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxxz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn yxxw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn yxyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxyz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn yxyw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn yxzx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxzy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxzz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn yxzw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn yxwx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn yxwy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn yxwz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn yxww(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.x,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn yyxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn yyxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn yyxz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn yyxw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn yyyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn yyyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn yyyz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn yyyw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn yyzx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn yyzy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn yyzz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn yyzw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn yywx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn yywy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn yywz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn yyww(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.y,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn yzxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn yzxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn yzxz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn yzxw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn yzyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn yzyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn yzyz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn yzyw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn yzzx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn yzzy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn yzzz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn yzzw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn yzwx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn yzwy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn yzwz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn yzww(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.z,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn ywxx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn ywxy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn ywxz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn ywxw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn ywyx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn ywyy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn ywyz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn ywyw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn ywzx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn ywzy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn ywzz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn ywzw(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn ywwx(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn ywwy(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn ywwz(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn ywww(self) -> BVec4 {
        BVec4 {
            x: self.y,
            y: self.w,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn zxxx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn zxxy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn zxxz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn zxxw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn zxyx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn zxyy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn zxyz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn zxyw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn zxzx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn zxzy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn zxzz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn zxzw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn zxwx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn zxwy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn zxwz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn zxww(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.x,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn zyxx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn zyxy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn zyxz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn zyxw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn zyyx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn zyyy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn zyyz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn zyyw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn zyzx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn zyzy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn zyzz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn zyzw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn zywx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn zywy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn zywz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn zyww(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.y,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn zzxx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn zzxy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn zzxz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn zzxw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn zzyx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn zzyy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn zzyz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn zzyw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn zzzx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn zzzy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn zzzz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn zzzw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn zzwx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn zzwy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn zzwz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn zzww(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.z,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn zwxx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn zwxy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn zwxz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn zwxw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn zwyx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn zwyy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn zwyz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn zwyw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn zwzx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn zwzy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn zwzz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn zwzw(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn zwwx(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn zwwy(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn zwwz(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn zwww(self) -> BVec4 {
        BVec4 {
            x: self.z,
            y: self.w,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn wxxx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn wxxy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn wxxz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn wxxw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn wxyx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn wxyy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn wxyz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn wxyw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn wxzx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn wxzy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn wxzz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn wxzw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn wxwx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn wxwy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn wxwz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn wxww(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.x,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn wyxx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn wyxy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn wyxz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn wyxw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn wyyx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn wyyy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn wyyz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn wyyw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn wyzx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn wyzy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn wyzz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn wyzw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn wywx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn wywy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn wywz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn wyww(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.y,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn wzxx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn wzxy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn wzxz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn wzxw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn wzyx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn wzyy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn wzyz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn wzyw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn wzzx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn wzzy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn wzzz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn wzzw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn wzwx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn wzwy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn wzwz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn wzww(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.z,
            z: self.w,
            w: self.w,
        }
    }
    #[inline]
    pub fn wwxx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.x,
            w: self.x,
        }
    }
    #[inline]
    pub fn wwxy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.x,
            w: self.y,
        }
    }
    #[inline]
    pub fn wwxz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.x,
            w: self.z,
        }
    }
    #[inline]
    pub fn wwxw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.x,
            w: self.w,
        }
    }
    #[inline]
    pub fn wwyx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.y,
            w: self.x,
        }
    }
    #[inline]
    pub fn wwyy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.y,
            w: self.y,
        }
    }
    #[inline]
    pub fn wwyz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.y,
            w: self.z,
        }
    }
    #[inline]
    pub fn wwyw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.y,
            w: self.w,
        }
    }
    #[inline]
    pub fn wwzx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.z,
            w: self.x,
        }
    }
    #[inline]
    pub fn wwzy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.z,
            w: self.y,
        }
    }
    #[inline]
    pub fn wwzz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.z,
            w: self.z,
        }
    }
    #[inline]
    pub fn wwzw(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.z,
            w: self.w,
        }
    }
    #[inline]
    pub fn wwwx(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.w,
            w: self.x,
        }
    }
    #[inline]
    pub fn wwwy(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.w,
            w: self.y,
        }
    }
    #[inline]
    pub fn wwwz(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.w,
            w: self.z,
        }
    }
    #[inline]
    pub fn wwww(self) -> BVec4 {
        BVec4 {
            x: self.w,
            y: self.w,
            z: self.w,
            w: self.w,
        }
    }
}
