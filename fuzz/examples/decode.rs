//! Prints what a fuzz input decodes to, as Rust literals for a regression test:
//! `cargo run --example decode -- <target> <file>` (from fuzz/).
use crustmesh_fuzz::{pslg, Bytes};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&args[2]).expect("read the input");
    let mut b = Bytes::new(&data);
    match args[1].as_str() {
        "refine" => {
            let which = b.u8();
            let min_angle = b.unit() * 34.0;
            let area_byte = b.u8();
            let flags = b.u8();
            let d = pslg(&mut b, 40);
            println!("which={which} min_angle={min_angle:?} area_byte={area_byte} flags={flags} scale={}", b.scale);
            println!("{:?}\npolygon: {:?}", d.pslg, d.polygon);
        }
        "optimize" => {
            let sel = b.u8();
            let min_angle = b.unit() * 30.0;
            let iterations = 1 + b.below(3);
            let flags = b.u8();
            let d = pslg(&mut b, 24);
            println!("sel={sel} min_angle={min_angle:?} iterations={iterations} flags={flags} scale={}", b.scale);
            println!("{:?}\npolygon: {:?}", d.pslg, d.polygon);
        }
        "structured" => {
            let which = b.u8();
            let divisions = b.u8();
            let (coords, starts) = crustmesh_fuzz::polygon(&mut b, 24);
            println!(
                "which={which} divisions={divisions} scale={}\ncoords: {coords:?}\nhole_starts: {starts:?}",
                b.scale
            );
        }
        "points" => {
            let coords = b.points(300);
            println!("{coords:?}");
        }
        t => panic!("unknown target {t}"),
    }
}
