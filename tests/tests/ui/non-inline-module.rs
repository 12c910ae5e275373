use lighting_core::light_model;

#[light_model]
mod m;

fn main() {}
