//! The validity map's CSV (`fvk-sce validity --csv`, docs/data/validity_map.csv and the larger cells
//! beside it) read band by band, for the examples that judge the closures against it.

/// One band of one cell: its excess against each closure, x = S_sim/S_pred − 1 with its
/// between-run error. Each example that includes this file reads the fields it needs.
#[allow(dead_code)]
pub struct MapBand {
    pub g: f64,
    pub n: usize,
    pub modes: String,
    pub n_lo: f64,
    pub n_hi: f64,
    pub dof: usize,
    pub first: (f64, f64),
    pub screened: Option<(f64, f64)>,
    /// Against the dynamic closure (absent from maps written before it existed).
    pub dynamic: Option<(f64, f64)>,
}

/// x ± σ (an excess S_sim/S_pred − 1) as the miss S_pred/S_sim − 1 ± its error σ/(1 + x)².
pub fn miss((x, e): (f64, f64)) -> (f64, f64) {
    (1.0 / (1.0 + x) - 1.0, e / ((1.0 + x) * (1.0 + x)))
}

/// Every band of the map at `path` (rows of failed cells, which have no bands, left out).
/// Panics on a CSV without the map's columns: these are the project's own files.
pub fn read_map(path: &str) -> std::io::Result<Vec<MapBand>> {
    let text = std::fs::read_to_string(path)?;
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| {
        head.iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{path} has no column {name} (rerun fvk-sce validity)"))
    };
    let c = [
        "g",
        "n",
        "modes",
        "n_lo",
        "n_hi",
        "dof",
        "excess",
        "excess_err",
        "excess_screened",
        "excess_screened_err",
    ]
    .map(col);
    let opt = |name: &str| head.iter().position(|h| *h == name);
    let (cd, cde) = (opt("excess_dynamic"), opt("excess_dynamic_err"));
    let mut out = Vec::new();
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let num = |k: usize| f[c[k]].parse::<f64>().ok();
        let (Some(x), Some(e)) = (num(6), num(7)) else {
            continue; // a failed cell: no bands
        };
        out.push(MapBand {
            g: num(0).unwrap(),
            n: f[c[1]].parse().unwrap(),
            modes: f[c[2]].to_string(),
            n_lo: num(3).unwrap(),
            n_hi: num(4).unwrap(),
            dof: f[c[5]].parse().unwrap(),
            first: (x, e),
            screened: num(8).zip(num(9)),
            dynamic: cd.zip(cde).and_then(|(a, b)| {
                let v = |k: usize| f.get(k).and_then(|x| x.parse::<f64>().ok());
                v(a).zip(v(b))
            }),
        });
    }
    Ok(out)
}
