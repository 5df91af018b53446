// Scratch: silhouettes of a clinic set (two-pass segmentation) against the
// same set rendered on black (grey segmentation): per view, the mean and
// largest differences of the row edges, and where along the height.
use recon::decode::{self};
use recon::prepare::{prepare, prepare_on};
use recon::segment::background::{learn, thumb_factor};
use recon::segment::ThresholdMode;
fn main() {
    let a = std::env::args().nth(1).unwrap();
    let b = std::env::args().nth(2).unwrap();
    let files: Vec<String> = (0..36).map(|k| format!("view_{k:03}.jpg")).collect();
    let read = |d: &str, f: &str| std::fs::read(format!("{d}/{f}")).unwrap();
    let info = decode::probe(&read(&a, &files[0]), "x").unwrap();
    let plan = decode::DecodePlan { factor: 1, exact_width: None };
    let first: Vec<_> = files.iter().map(|f| prepare(&read(&a, f), f, &plan, ThresholdMode::Auto).unwrap()).collect();
    let thumbs: Vec<_> = first.iter().map(|p| p.thumbnail.clone().unwrap()).collect();
    let model = learn(&thumbs, thumb_factor(info.width), &files).unwrap();
    let mut all = Vec::new();
    let mut bands: std::collections::BTreeMap<usize, Vec<f64>> = Default::default();
    for (k, f) in files.iter().enumerate().step_by(3) {
        let s = prepare_on(&read(&a, f), f, &plan, &model, k, None).unwrap().silhouette.unwrap();
        let r = prepare(&read(&b, f), f, &plan, ThresholdMode::Auto).unwrap().silhouette.unwrap();
        let (t, bot) = r.row_range();
        let mut worst = (0.0f64, 0usize, 'x');
        let mut sum = 0.0;
        let mut n = 0;
        for y in t..=bot {
            if let (Some(p), Some(q)) = (s.row_extent(y), r.row_extent(y)) {
                let dl = -(p.0 - q.0);
                let dr = p.1 - q.1; // + = clinic silhouette wider
                for (d, side) in [(dl, 'l'), (dr, 'r')] {
                    sum += d;
                    n += 1;
                    all.push(d);
                    bands.entry(y / 25 * 25).or_default().push(d);
                    if d.abs() > worst.0.abs() {
                        worst = (d, y, side);
                    }
                }
            } else if s.row_extent(y).is_none() {
                worst = (-99.0, y, 'm');
            }
        }
        let (ct, cb) = s.row_range();
        println!(
            "view {k:2}: mean {:+.2} px, worst {:+.1} at row {} {} (rows ref {t}-{bot}, clinic {ct}-{cb})",
            sum / n as f64,
            worst.0,
            worst.1,
            worst.2
        );
    }
    for (y, v) in bands.iter_mut() {
        v.sort_by(|x, y| x.total_cmp(y));
        println!("rows {y}: median {:+.2} ({} edges)", v[v.len() / 2], v.len());
    }
    all.sort_by(|x, y| x.total_cmp(y));
    println!(
        "all: median {:+.2}, 5% {:+.2}, 95% {:+.2}",
        all[all.len() / 2],
        all[all.len() / 20],
        all[all.len() * 19 / 20]
    );
}
