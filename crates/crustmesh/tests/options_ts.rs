//! The npm package's TypeScript option types (web/src/*.ts) name exactly the options the core reads
//! (serde's camelCase names of each options struct), plus the few the binding takes apart itself;
//! and every string of their union types is a value the core's enums read. Run with
//! `cargo test -p crustmesh --features serde --test options_ts`.

use crustmesh::cocone::CoconeOptions;
use crustmesh::crust3d::Crust3dOptions;
use crustmesh::fem::{Preconditioner, SolveOptions};
use crustmesh::mesh3d::Mesh3dOptions;
use crustmesh::optimize::{OptimizeOptions, Smoothing};
use crustmesh::options::field_names;
use crustmesh::ruppert::{Encroachment, Order, RefineOptions};
use crustmesh::sampling::SampleOptions;
use crustmesh::smoothing::{Boundary, Density, SmoothOptions};
use crustmesh::structured::StructuredOptions;
use serde::de::value::{Error as ValueError, StrDeserializer};
use serde::de::{DeserializeOwned, IntoDeserializer};
use serde::Deserialize;
use std::collections::BTreeSet;

fn source(file: &str) -> String {
    let path = format!("{}/../../web/src/{file}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The body of `export interface name { ... }` (up to the first line that is a lone `}`).
fn interface(file: &str, name: &str) -> String {
    let text = source(file);
    let start = text
        .find(&format!("export interface {name} {{"))
        .unwrap_or_else(|| panic!("{file}: no `export interface {name}`"));
    let body = &text[start..];
    let end = body.find("\n}").unwrap_or_else(|| panic!("{file}: `{name}` not closed"));
    body[..end].lines().skip(1).collect::<Vec<_>>().join("\n")
}

/// The field names of an interface body: `name?: type;` lines (comments skipped).
fn keys(body: &str) -> Vec<(String, String)> {
    body.lines()
        .map(str::trim)
        .filter(|l| !l.starts_with("/*") && !l.starts_with('*') && !l.starts_with("//"))
        .filter_map(|l| {
            let (name, ty) = l.split_once(':')?;
            let name = name.trim_end_matches('?');
            (!name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric()))
                .then(|| (name.to_string(), ty.to_string()))
        })
        .collect()
}

/// Checks the interface against `T`'s names; `binding` are the names the binding handles itself.
fn same_names<T: DeserializeOwned>(file: &str, name: &str, binding: &[&str]) -> Vec<(String, String)> {
    let fields = keys(&interface(file, name));
    let ts: BTreeSet<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
    let core: BTreeSet<&str> = field_names::<T>().iter().chain(binding).copied().collect();
    assert!(!field_names::<T>().is_empty(), "{name}: no names from serde");
    let missing: Vec<_> = core.difference(&ts).collect();
    let extra: Vec<_> = ts.difference(&core).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "{file} {name}: not in TypeScript {missing:?}, not in the core {extra:?}"
    );
    fields
}

/// The quoted strings of a TypeScript union type (`'lens' | 'circle'`).
fn literals(ty: &str) -> Vec<String> {
    ty.split('\'').skip(1).step_by(2).map(str::to_string).collect()
}

/// Every literal of the field's union type reads as a value of `E`.
fn values<E: DeserializeOwned>(fields: &[(String, String)], field: &str) {
    let (_, ty) = fields.iter().find(|(k, _)| k == field).unwrap_or_else(|| panic!("no field {field}"));
    let all = literals(ty);
    assert!(!all.is_empty(), "{field}: no string literals in `{ty}`");
    for v in all {
        let d: StrDeserializer<ValueError> = v.as_str().into_deserializer();
        assert!(E::deserialize(d).is_ok(), "{field}: '{v}' is not a value the core reads");
    }
}

#[test]
fn option_interfaces_name_the_core_options() {
    let refine = same_names::<RefineOptions>("mesh.ts", "RefineOptions", &["size"]);
    values::<Encroachment>(&refine, "encroachment");
    values::<Order>(&refine, "order");
    let smooth = same_names::<SmoothOptions>("optimize.ts", "SmoothOptions", &[]);
    values::<Boundary>(&smooth, "boundary");
    values::<Density>(&smooth, "density");
    let optimize = same_names::<OptimizeOptions>("optimize.ts", "OptimizeOptions", &[]);
    values::<Smoothing>(&optimize, "smoothing");
    same_names::<Mesh3dOptions>("mesh3d.ts", "Mesh3dOptions", &["onProgress"]);
    same_names::<SolveOptions>("fem.ts", "SolveOptions", &[]);
    same_names::<StructuredOptions>("structured.ts", "StructuredOptions", &[]);
    same_names::<SampleOptions>("reconstruct.ts", "SampleOptions", &[]);
    same_names::<Crust3dOptions>("space.ts", "Crust3dOptions", &[]);
    same_names::<CoconeOptions>("space.ts", "CoconeOptions", &[]);
}

#[test]
fn preconditioner_names_are_the_core_values() {
    let text = source("fem.ts");
    let line = text.lines().find(|l| l.starts_with("export type Preconditioner")).expect("the Preconditioner type");
    let all = literals(line);
    assert_eq!(all.len(), 3, "{line}");
    for v in all {
        let d: StrDeserializer<ValueError> = v.as_str().into_deserializer();
        assert!(Preconditioner::deserialize(d).is_ok(), "'{v}' is not a preconditioner the core reads");
    }
}

#[test]
fn the_parser_finds_a_drifted_name() {
    // The check could fail: an interface with a misspelt name is caught.
    let body = "  minAngle?: number;\n  maxAreaa?: number;\n  /** a comment: with a colon */";
    let names: Vec<_> = keys(body).into_iter().map(|(k, _)| k).collect();
    assert_eq!(names, ["minAngle", "maxAreaa"]);
    assert!(!field_names::<RefineOptions>().contains(&"maxAreaa"));
}

#[test]
fn counts_read_from_numbers() {
    use crustmesh::options::{count, finite_count};
    let f = |v: f64| count(IntoDeserializer::<ValueError>::into_deserializer(v)).map_err(|e| e.to_string());
    assert_eq!(f(3.0), Ok(3));
    assert_eq!(f(f64::INFINITY), Ok(u32::MAX as usize));
    assert_eq!(f(1.5), Err("1.5: expected a non-negative integer (Infinity: no limit)".to_string()));
    assert_eq!(f(-1.0), Err("-1: expected a non-negative integer (Infinity: no limit)".to_string()));
    assert!(f(f64::NAN).is_err());
    let g = |v: f64| finite_count(IntoDeserializer::<ValueError>::into_deserializer(v)).map_err(|e| e.to_string());
    assert_eq!(g(4.0), Ok(4));
    assert_eq!(g(f64::INFINITY), Err("Infinity: expected a non-negative integer".to_string()));
    let i = |v: i64| count(IntoDeserializer::<ValueError>::into_deserializer(v)).map_err(|e| e.to_string());
    assert_eq!(i(7), Ok(7));
    assert!(i(-2).is_err());
}
