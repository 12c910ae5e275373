//! The typed intermediate representation of a light model.
//!
//! Every node keeps the extent (`Sp`) of the Rust tokens it came from, so the
//! WGSL writer can record which Rust tokens produced which WGSL bytes.

use crate::span::Sp;

/// A type of the subset.
#[derive(Clone, Debug, PartialEq)]
pub enum Ty {
    Unit,
    /// The type of `return`, `break` and `continue`: unifies with anything.
    Never,
    Bool,
    I32,
    U32,
    F32,
    /// `Vec2`, `Vec3`, `Vec4` (f32 components).
    Vec(u8),
    /// `Mat2`, `Mat3`, `Mat4`: square, column-major, f32 (WGSL `matNxN<f32>`).
    Mat(u8),
    /// An integer literal whose type is not yet known; index into the
    /// function's inference table. Defaults to `i32`, as in Rust.
    IntVar(usize),
    /// A struct of the module (index into `Model::structs`).
    Struct(usize),
    /// `[T; N]`.
    Array(Box<Ty>, u32),
    /// `&[T]`, a parameter only: a runtime-sized array in a module-scope
    /// storage binding named after the parameter (see `Model::bindings`).
    Slice(Box<Ty>),
    /// A type error was already reported; suppresses follow-up errors.
    Error,
}

impl Ty {
    pub fn is_float_like(&self) -> bool {
        matches!(self, Ty::F32 | Ty::Vec(_))
    }
    pub fn is_int(&self) -> bool {
        matches!(self, Ty::I32 | Ty::U32 | Ty::IntVar(_))
    }
}

/// Operations whose GPU accuracy differs from a correctly rounded CPU result;
/// counted per function (transitively) so parity bounds can be derived from
/// the WGSL accuracy rules.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OpCounts {
    /// `+ - *` and friends: correctly rounded, but may be contracted to fma.
    pub arith: u32,
    /// `/` and `recip`: 2.5 ULP.
    pub div: u32,
    /// `sqrt`, `length`, `normalize`, `distance`: inherited from inverseSqrt.
    pub sqrt: u32,
    /// `exp`, `exp2`, `ln`, `log2`, `powf`.
    pub exp_log: u32,
    /// `sin`, `cos`, `tan` and the inverse and hyperbolic functions.
    pub trig: u32,
}

impl OpCounts {
    pub fn add(&mut self, o: &OpCounts) {
        // Saturating: a count is a figure, never a reason to fail.
        self.arith = self.arith.saturating_add(o.arith);
        self.div = self.div.saturating_add(o.div);
        self.sqrt = self.sqrt.saturating_add(o.sqrt);
        self.exp_log = self.exp_log.saturating_add(o.exp_log);
        self.trig = self.trig.saturating_add(o.trig);
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    And,
    Or,
    BitAnd,
    BitOr,
    BitXor,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

impl BinOp {
    pub fn wgsl(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Rem => "%",
            BinOp::And => "&&",
            BinOp::Or => "||",
            BinOp::BitAnd => "&",
            BinOp::BitOr => "|",
            BinOp::BitXor => "^",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    Neg,
    /// `!` on `bool`.
    Not,
    /// `!` on integers (bitwise complement).
    BitNot,
}

/// A literal.
/// How a float literal was written: with its type (`0.5_f32`, `1f32`, or
/// made by the translator), or without a suffix (`0.5`), whose type Rust
/// infers from its uses, `f64` where nothing makes it `f32`: `wide` is its
/// value as an `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FloatLit {
    Typed,
    Untyped { wide: f64 },
}

#[derive(Clone, Debug)]
pub enum Lit {
    /// The f32 value, as Rust rounds the literal.
    /// A float and how it was written (see [`FloatLit`]).
    Float(f32, FloatLit),
    Int(i128),
    Bool(bool),
}

#[derive(Clone, Debug)]
pub struct Expr {
    pub kind: ExprKind,
    pub ty: Ty,
    pub sp: Sp,
}

#[derive(Clone, Debug)]
pub enum ExprKind {
    Lit(Lit),
    Local(usize),
    /// A constant of the module (index into `Model::consts`).
    Const(usize),
    Unary(UnOp, Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// A call of a module function (index into `Model::fns`).
    Call(usize, Vec<Expr>),
    /// A WGSL built-in function, written as is.
    Builtin(&'static str, Vec<Expr>),
    /// A helper function that gives WGSL Rust's meaning (see `names::Helper`).
    Helper(crate::names::Helper, Vec<Expr>),
    /// A value constructor: `vec3<f32>(...)`, a struct literal, an array.
    Construct(Ty, Vec<Expr>),
    /// A vector component or struct field, by WGSL name.
    Field(Box<Expr>, String),
    Index(Box<Expr>, Box<Expr>),
    Cast(Box<Expr>, Ty),
    If(Box<Expr>, Box<Block>, Option<Box<Expr>>),
    Block(Box<Block>),
    Loop(Box<Loop>),
    Return(Option<Box<Expr>>),
    Break,
    Continue,
    /// `place = value` or `place op= value`.
    Assign(Box<Expr>, Option<BinOp>, Box<Expr>),
}

#[derive(Clone, Debug)]
pub enum Loop {
    /// `for var in start..end { body }`
    For {
        var: usize,
        start: Expr,
        end: Expr,
        body: Block,
    },
    While {
        cond: Expr,
        body: Block,
    },
    /// `loop { body }`
    Forever {
        body: Block,
    },
}

#[derive(Clone, Debug)]
pub struct Block {
    pub stmts: Vec<Stmt>,
    pub tail: Option<Expr>,
    pub sp: Sp,
}

#[derive(Clone, Debug)]
pub enum Stmt {
    Let {
        local: usize,
        init: Option<Expr>,
        sp: Sp,
    },
    Expr(Expr),
}

/// A local variable (parameters included).
#[derive(Clone, Debug)]
pub struct Local {
    pub wgsl_name: String,
    pub ty: Ty,
    /// Declared `mut`, or assigned after a `let` without initialiser.
    pub mutable: bool,
}

#[derive(Clone, Debug)]
pub struct Param {
    pub local: usize,
    /// The parameter's own WGSL name (differs from the local's when the
    /// parameter is `mut` and the body works on a copy).
    pub wgsl_name: String,
    pub ty: Ty,
}

#[derive(Clone, Debug)]
pub struct Function {
    pub name: String,
    pub wgsl_name: String,
    pub name_sp: Sp,
    pub doc: Vec<String>,
    pub params: Vec<Param>,
    pub ret: Ty,
    pub locals: Vec<Local>,
    pub body: Block,
    /// Direct dependencies.
    pub calls: Vec<usize>,
    pub consts: Vec<usize>,
    pub helpers: Vec<crate::names::Helper>,
    pub structs: Vec<usize>,
    /// Operation counts of this function's own body.
    pub ops: OpCounts,
}

#[derive(Clone, Debug)]
pub struct Const {
    pub name: String,
    pub wgsl_name: String,
    pub doc: Vec<String>,
    pub ty: Ty,
    pub value: Expr,
    pub consts: Vec<usize>,
    pub structs: Vec<usize>,
}

#[derive(Clone, Debug)]
pub struct Field {
    pub name: String,
    pub wgsl_name: String,
    pub ty: Ty,
    pub sp: Sp,
}

#[derive(Clone, Debug)]
pub struct Struct {
    pub name: String,
    pub wgsl_name: String,
    pub doc: Vec<String>,
    pub fields: Vec<Field>,
    pub sp: Sp,
    /// Structs used by its fields.
    pub structs: Vec<usize>,
    /// Explicit padding of the WGSL declaration, in 4-byte words: before
    /// each field, then at the end (`fields.len() + 1` entries once laid
    /// out, empty before). The WGSL struct holds these as `u32` members, so
    /// its natural layout is its GPU layout and no consumer that drops
    /// `@align`/`@size` (naga's writers, naga_oil) can change it.
    pub pads: Vec<u32>,
}

/// A module-scope storage binding: every slice parameter of that name, in
/// every function, is this one runtime-sized array.
#[derive(Clone, Debug)]
pub struct Binding {
    /// The parameter's Rust name.
    pub name: String,
    /// The WGSL variable (the parameter's name, escaped as any identifier).
    pub wgsl_name: String,
    /// The element type.
    pub elem: Ty,
    /// Where it was first declared.
    pub sp: Sp,
}

/// The bind group of a model's storage bindings (binding `k` is
/// `Model::bindings[k]`).
pub const BINDING_GROUP: u32 = 1;

/// A whole translated module.
#[derive(Clone, Debug, Default)]
pub struct Model {
    pub structs: Vec<Struct>,
    pub consts: Vec<Const>,
    pub fns: Vec<Function>,
    /// Storage bindings of slice parameters, in order of first appearance.
    pub bindings: Vec<Binding>,
    /// Every WGSL name at module scope (items and bindings), which no
    /// function's local may take: one set, shared by every function's fresh
    /// names in the front end and the WGSL writer.
    pub scope: std::rc::Rc<std::collections::HashSet<String>>,
}

/// The padded element type of `[elem; N]` in a struct, if it needs padding
/// (see [`crate::names::Pad`]).
pub fn pad_of(elem: &Ty) -> Option<crate::names::Pad> {
    use crate::names::Pad;
    match elem {
        Ty::F32 => Some(Pad::F32),
        Ty::I32 | Ty::IntVar(_) => Some(Pad::I32),
        Ty::U32 => Some(Pad::U32),
        Ty::Vec(2) => Some(Pad::Vec2),
        _ => None,
    }
}
