//! Plain-text rendering of reports for the terminal.

use std::fmt::Write as _;

use crate::report::MeasureReport;

fn list(xs: &[f64], prec: usize) -> String {
    xs.iter()
        .map(|x| format!("{x:>width$.prec$}", width = prec + 4))
        .collect::<Vec<_>>()
        .join(" ")
}

/// A readable multi-line rendering of a measure report.
pub fn measure_text(r: &MeasureReport) -> String {
    let mut s = String::new();
    if let Some(name) = &r.robot {
        let _ = writeln!(s, "robot            {name}");
    }
    if let Some(l) = r.length_scale {
        let _ = writeln!(s, "length scale L = {l} m (J's linear rows divided by L)");
    }
    if let Some(t) = &r.theta_deg {
        let _ = writeln!(s, "theta [deg]      {}", list(t, 3));
    }
    let _ = writeln!(s, "J (6x{}, linear rows on top, angular below)", r.n);
    for row in &r.jacobian {
        let _ = writeln!(s, "  {}", list(row, 5));
    }
    let _ = writeln!(s, "singular values  {}", list(&r.singular_values, 6));
    let _ = writeln!(s, "f sigma_m f=1..{} {}", r.n, list(&r.sigma_fail, 6));
    let _ = writeln!(
        s,
        "K                {:.6}   worst joint F = {}",
        r.k, r.worst_joint
    );
    let _ = writeln!(s, "isotropy I       {:.6}", r.isotropy);
    let _ = writeln!(s, "sigma_ave        {:.6}", r.sigma_ave);
    let _ = writeln!(
        s,
        "eq. 4 bound      {:.6}   (sigma = {})",
        r.bound, r.bound_sigma
    );
    if let Some(g) = &r.grad_k {
        let _ = writeln!(s, "grad K [1/rad]   {}", list(g, 6));
    }
    if let Some(g) = &r.grad_i {
        let _ = writeln!(s, "grad I [1/rad]   {}", list(g, 6));
    }
    if let Some(p) = &r.pose {
        let _ = writeln!(s, "position [m]     {}", list(&p.position, 6));
        for (i, row) in p.rotation.iter().enumerate() {
            let label = if i == 0 {
                "rotation         "
            } else {
                "                 "
            };
            let _ = writeln!(s, "{label}{}", list(row, 6));
        }
    }
    s
}
