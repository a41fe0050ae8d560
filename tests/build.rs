//! Compiles the C logger shim: FMI's logger callback is C-variadic, which Rust cannot define.

fn main() {
    println!("cargo::rerun-if-changed=support/logger.c");
    cc::Build::new()
        .file("support/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("schuler_tests_logger");
}
