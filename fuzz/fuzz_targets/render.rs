//! crustmesh-render's `Scene` under random edits: layers of segments (of any width, hairlines
//! among them), discs, circles, polygons and arrows at coordinates from the canvas to far off it
//! (and non-finite ones), layers cleared and refilled with the same items or a few replaced, shown
//! and hidden, the view panned and zoomed. No panic, and after every edit the incrementally drawn
//! frame (its redrawn regions disjoint, inside the canvas) is byte for byte the frame of a scene
//! filled the same way and drawn from scratch. `FUZZ_DEBUG=1` prints the scene before each frame.
#![no_main]
use crustmesh_fuzz::Bytes;
use crustmesh_render::{Clip, Item, Rgba, Scene, Shape, Style, View};
use libfuzzer_sys::fuzz_target;

const W: u32 = 96;
const H: u32 = 64;

fn coordinate(b: &mut Bytes) -> f64 {
    match b.u8() % 16 {
        0 => f64::NAN,
        1 => 1e300 * if b.bool() { 1.0 } else { -1.0 },
        2 => (b.u8() as f64 - 128.0) * 40.0,
        _ => (b.u8() as f64) * 0.4 - 5.0 + b.unit() * 0.37,
    }
}

fn item(b: &mut Bytes) -> Item {
    let p = |b: &mut Bytes| [coordinate(b), coordinate(b)];
    let shape = match b.u8() % 6 {
        0 | 1 => Shape::segment(p(b), p(b)),
        2 => Shape::Disc(p(b)),
        3 => Shape::Circle(p(b), b.unit() * 30.0),
        4 => Shape::Polygon(vec![p(b), p(b), p(b)].into_boxed_slice()),
        _ => Shape::Arrow(p(b), p(b)),
    };
    let widths: [f32; 6] = [1.0, 1.0, 0.5, 1.5, 2.5, 4.0];
    let color = Rgba::new(b.u8(), b.u8(), b.u8(), if b.bool() { 255 } else { b.u8() });
    let style = Style { color, width: widths[b.u8() as usize % widths.len()], radius: 1.0 + b.unit() as f32 * 4.0 };
    Item { shape, style }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::raw(data);
    let mut live = Scene::new(W, H).unwrap();
    let layers: Vec<usize> = ["a", "b", "c"].iter().map(|n| live.layer(n)).collect();
    let mut content: Vec<Vec<Item>> = vec![Vec::new(); 3];
    let mut visible = [true; 3];
    let mut view = View::default();
    live.set_view(view);
    for _step in 0..12 {
        if b.left() == 0 {
            break;
        }
        let l = b.u8() as usize % 3;
        match b.u8() % 6 {
            // Refill with new items.
            0 | 1 => {
                content[l] = (0..1 + b.u8() % 12).map(|_| item(&mut b)).collect();
                live.clear(layers[l]).unwrap();
                for it in &content[l] {
                    live.push(layers[l], it.clone()).unwrap();
                }
            }
            // Refill with the same items, one replaced.
            2 => {
                if !content[l].is_empty() {
                    let k = b.u8() as usize % content[l].len();
                    content[l][k] = item(&mut b);
                }
                live.clear(layers[l]).unwrap();
                for it in &content[l] {
                    live.push(layers[l], it.clone()).unwrap();
                }
            }
            // Add to a layer without clearing it.
            3 => {
                let it = item(&mut b);
                content[l].push(it.clone());
                live.push(layers[l], it).unwrap();
            }
            4 => {
                visible[l] = !visible[l];
                live.set_visible(layers[l], visible[l]).unwrap();
            }
            _ => {
                view = View { scale: 0.5 + b.unit() * 2.0, tx: coordinate(&mut b).clamp(-50.0, 50.0), ty: b.unit() * 10.0, y_up: b.bool(), dpr: 1.0 };
                if !(view.tx.is_finite()) {
                    view.tx = 0.0;
                }
                live.set_view(view);
            }
        }
        if std::env::var_os("FUZZ_DEBUG").is_some() { eprintln!("view {view:?} visible {visible:?}\n{content:#?}"); }
        let union = live.render();
        let regions = live.regions().to_vec();
        let canvas = Clip { x0: 0, y0: 0, x1: W as i32, y1: H as i32 };
        for (i, r) in regions.iter().enumerate() {
            assert!(!r.is_empty() && r.intersect(&canvas) == *r, "region {r:?} outside the canvas");
            for s in &regions[i + 1..] {
                assert!(r.intersect(s).is_empty(), "regions {r:?} and {s:?} overlap");
            }
        }
        assert_eq!(union, regions.iter().fold(Clip::EMPTY, |d, r| d.union(r)));
        let mut fresh = Scene::new(W, H).unwrap();
        fresh.set_view(view);
        for (k, items) in content.iter().enumerate() {
            let id = fresh.layer(["a", "b", "c"][k]);
            for it in items {
                fresh.push(id, it.clone()).unwrap();
            }
            fresh.set_visible(id, visible[k]).unwrap();
        }
        fresh.render();
        let (a, f) = (live.pixmap().data(), fresh.pixmap().data());
        if let Some(k) = (0..a.len()).find(|&k| a[k] != f[k]) {
            let k = k / 4;
            panic!(
                "the incremental frame differs from a full redraw at ({}, {}): {:?} vs {:?}; regions {regions:?}",
                k % W as usize,
                k / W as usize,
                &a[4 * k..4 * k + 4],
                &f[4 * k..4 * k + 4]
            );
        }
    }
});
