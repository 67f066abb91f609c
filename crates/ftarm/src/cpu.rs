//! The instruction-set extensions a native build was compiled for (`.cargo/config.toml`:
//! x86-64-v3), checked at start-up so that an older CPU gets a message instead of a crash on
//! an illegal instruction.

/// The features this binary was compiled to use that the running CPU lacks, as a message
/// that says how to build for it; `None` when every one is present (or off x86-64).
pub fn unsupported() -> Option<String> {
    let missing = missing();
    (!missing.is_empty()).then(|| {
        format!(
            "this build of ftarm uses CPU features this processor lacks ({}); rebuild it with \
             RUSTFLAGS=\"-C target-cpu=native\" (or x86-64 for a portable binary)",
            missing.join(", ")
        )
    })
}

#[cfg(target_arch = "x86_64")]
fn missing() -> Vec<&'static str> {
    let mut missing = Vec::new();
    macro_rules! check {
        ($($feature:tt),*) => {$(
            if cfg!(target_feature = $feature) && !std::arch::is_x86_feature_detected!($feature) {
                missing.push($feature);
            }
        )*};
    }
    check!(
        "avx", "avx2", "fma", "bmi1", "bmi2", "lzcnt", "movbe", "f16c"
    );
    missing
}

#[cfg(not(target_arch = "x86_64"))]
fn missing() -> Vec<&'static str> {
    Vec::new()
}
