//! Parsing joint-angle lists such as `--theta-deg "0,23,132,316,307,273,114"`.

use ftarm::error::{Error, Result};

/// Parses comma- or space-separated finite numbers; `what` names the argument in errors. In a
/// comma-separated list every value must be there: "0,,0" says which one is empty.
pub(crate) fn parse_list(text: &str, what: &str) -> Result<Vec<f64>> {
    let mut out = Vec::new();
    let tokens: Vec<&str> = if text.contains(',') {
        text.split(',').map(str::trim).collect()
    } else {
        text.split_whitespace().collect()
    };
    for (i, &tok) in tokens.iter().enumerate() {
        if tok.is_empty() {
            return Err(Error::invalid(what, format!("value {} is empty", i + 1)));
        }
        let x: f64 = tok.parse().map_err(|_| {
            Error::invalid(what, format!("value {} ('{tok}') is not a number", i + 1))
        })?;
        if !x.is_finite() {
            return Err(Error::invalid(
                what,
                format!("value {} ('{tok}') is not finite", i + 1),
            ));
        }
        out.push(x);
    }
    if out.is_empty() {
        return Err(Error::invalid(what, "no values given"));
    }
    Ok(out)
}

/// Parses 1-based joint numbers (`--lock 4,5`) into 0-based indices for an n-joint robot.
pub(crate) fn parse_joints(text: &str, n: usize, what: &str) -> Result<Vec<usize>> {
    let mut out = Vec::new();
    for tok in text
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
    {
        let j: usize = tok.parse().map_err(|_| {
            Error::invalid(what, format!("'{tok}' is not a joint number (1 to {n})"))
        })?;
        if j == 0 || j > n {
            return Err(Error::invalid(
                what,
                format!("joint {j} does not exist (the robot has joints 1 to {n})"),
            ));
        }
        if !out.contains(&(j - 1)) {
            out.push(j - 1);
        }
    }
    Ok(out)
}
