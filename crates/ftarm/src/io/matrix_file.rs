//! Reading a raw 6×n Jacobian from text: 6 non-empty rows of n numbers separated by spaces
//! or commas (`#` starts a comment), as for eq. 5.

use crate::error::{Error, Result};
use crate::model::robot::MAX_JOINTS;
use crate::reference::kinematics::Jacobian;
use crate::reference::measures::TASK_DIM;

/// Parses a 6×n matrix; `source` names the file in errors.
pub fn parse_matrix(text: &str, source: &str) -> Result<Jacobian> {
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for (line_no, line) in text.lines().enumerate() {
        let content = line.split('#').next().unwrap_or("").trim();
        let content = content.trim_start_matches('[').trim_end_matches(']').trim();
        if content.is_empty() {
            continue;
        }
        let mut row = Vec::new();
        for (col, tok) in content
            .split(|c: char| c == ',' || c.is_whitespace() || c == ';')
            .filter(|t| !t.is_empty())
            .enumerate()
        {
            let x: f64 = tok.parse().map_err(|_| {
                Error::invalid(
                    format!("{source}: line {}, entry {}", line_no + 1, col + 1),
                    format!("'{tok}' is not a number"),
                )
            })?;
            if !x.is_finite() {
                return Err(Error::invalid(
                    format!("{source}: line {}, entry {}", line_no + 1, col + 1),
                    format!("'{tok}' is not finite"),
                ));
            }
            row.push(x);
        }
        if let Some(first) = rows.first()
            && first.len() != row.len()
        {
            return Err(Error::invalid(
                format!("{source}: line {}", line_no + 1),
                format!(
                    "has {} entries but the first row has {}",
                    row.len(),
                    first.len()
                ),
            ));
        }
        if row.len() > MAX_JOINTS {
            return Err(Error::invalid(
                format!("{source}: line {}", line_no + 1),
                format!(
                    "has {} columns; at most {MAX_JOINTS} are allowed",
                    row.len()
                ),
            ));
        }
        rows.push(row);
    }
    if rows.len() != TASK_DIM {
        return Err(Error::invalid(
            source,
            format!("a Jacobian needs {TASK_DIM} rows, found {}", rows.len()),
        ));
    }
    let n = rows[0].len();
    Ok(Jacobian::from_fn(n, |r, c| rows[r][c]))
}
