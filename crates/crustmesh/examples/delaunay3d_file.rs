//! `cargo run --release -p crustmesh --example delaunay3d_file -- FILE.node [RUNS] [--check]`: reads a
//! TetGen `.node` file (a header line `count 3 attributes markers`, then `id x y z ...` per point,
//! `#` comments), times `crustmesh::delaunay3d::delaunay3d` alone (not the file I/O; the best of
//! `RUNS`, default 1) and prints one line `points N tetrahedra T seconds S wall W`: `S` is the CPU
//! time of the thread (Linux `/proc/thread-self/schedstat`, nanoseconds; the wall time elsewhere),
//! comparable with TetGen's own timings, which are `clock()` CPU time, and steadier than the wall
//! time `W` on a shared machine. With `--check` it also runs the exact checker. Used by
//! `bench/delaunay3d-peers.py`.

use std::time::Instant;

fn read_node(path: &str) -> Result<Vec<f64>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let mut lines = text.lines().map(|l| l.split('#').next().unwrap_or("").trim()).filter(|l| !l.is_empty());
    let header: Vec<usize> = lines
        .next()
        .ok_or("empty file")?
        .split_whitespace()
        .map(|w| w.parse().map_err(|e| format!("header: {e}")))
        .collect::<Result<_, _>>()?;
    let (count, dim) = (header.first().copied().unwrap_or(0), header.get(1).copied().unwrap_or(3));
    if dim != 3 {
        return Err(format!("dimension {dim}, expected 3"));
    }
    let mut coords = Vec::with_capacity(3 * count);
    for line in lines.take(count) {
        let mut words = line.split_whitespace().skip(1);
        for _ in 0..3 {
            let w = words.next().ok_or_else(|| format!("short line: {line}"))?;
            coords.push(w.parse::<f64>().map_err(|e| format!("{w}: {e}"))?);
        }
    }
    if coords.len() != 3 * count {
        return Err(format!("{} points, header says {count}", coords.len() / 3));
    }
    Ok(coords)
}

/// CPU time of this thread in seconds, when the OS tells it.
fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: u64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns as f64 * 1e-9)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let check = args.iter().any(|a| a == "--check");
    let rest: Vec<&String> = args.iter().filter(|a| !a.starts_with("--")).collect();
    let Some(path) = rest.first() else {
        eprintln!("usage: delaunay3d_file FILE.node [RUNS] [--check]");
        std::process::exit(2);
    };
    let runs: usize = rest.get(1).and_then(|r| r.parse().ok()).unwrap_or(1).max(1);
    let coords = read_node(path).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1);
    });
    let (mut best, mut best_wall) = (f64::INFINITY, f64::INFINITY);
    let mut mesh = None;
    for _ in 0..runs {
        let (c, t) = (cpu_seconds(), Instant::now());
        let m = crustmesh::delaunay3d::delaunay3d(&coords).unwrap_or_else(|e| {
            eprintln!("delaunay3d: {e}");
            std::process::exit(1);
        });
        let wall = t.elapsed().as_secs_f64();
        let cpu = match (c, cpu_seconds()) {
            (Some(a), Some(b)) => b - a,
            _ => wall,
        };
        best = best.min(cpu);
        best_wall = best_wall.min(wall);
        mesh = Some(m);
    }
    let mesh = mesh.expect("at least one run");
    if check {
        if let Err(e) = crustmesh::delaunay3d::check(&coords, &mesh) {
            eprintln!("check failed: {e}");
            std::process::exit(1);
        }
    }
    println!("points {} tetrahedra {} seconds {best:.4} wall {best_wall:.4}", coords.len() / 3, mesh.len());
}

/// The same kernel built for `wasm32-unknown-unknown` (`cargo build --release -p crustmesh --example
/// delaunay3d_file --target wasm32-unknown-unknown`), driven from JavaScript without wasm-bindgen:
/// `buffer(3 n)` returns where to write the coordinates, `triangulate()` returns the number of
/// tetrahedra (or -1 on an error). bench/delaunay3d-peers.py times the call in Node.
#[cfg(target_arch = "wasm32")]
mod wasm {
    use std::sync::Mutex;

    static COORDS: Mutex<Vec<f64>> = Mutex::new(Vec::new());

    #[no_mangle]
    pub extern "C" fn buffer(len: usize) -> *mut f64 {
        let mut coords = COORDS.lock().unwrap_or_else(|e| e.into_inner());
        *coords = vec![0.0; len];
        coords.as_mut_ptr()
    }

    #[no_mangle]
    pub extern "C" fn triangulate() -> i32 {
        let coords = COORDS.lock().unwrap_or_else(|e| e.into_inner());
        match crustmesh::delaunay3d::delaunay3d(&coords) {
            Ok(mesh) => mesh.len() as i32,
            Err(_) => -1,
        }
    }
}
