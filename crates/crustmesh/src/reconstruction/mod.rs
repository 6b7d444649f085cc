//! Curve reconstruction (the first chapter): [`curve`]s, their [`medial_axis`] and local feature
//! size ([`lfs`]), epsilon-samples ([`sampling`]), and the reconstructions from a sample, the
//! [`crust`] and the [`nn_crust`], whose results are a [`Reconstruction`]: an edge set over the
//! samples and the curves assembled from it (the npm package's `CrustResult`).

pub mod crust;
pub mod curve;
pub mod lfs;
pub mod medial_axis;
pub mod nn_crust;
pub mod sampling;

/// Edges between samples and the curves they form.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Reconstruction {
    /// Pairs of sample ids, each edge once, the smaller id first, sorted.
    pub edges: Vec<u32>,
    /// One ordered chain of sample ids per connected component (of two or more samples).
    pub curves: Vec<Vec<u32>>,
    /// Per component: whether it is a closed loop (its chain returns to its first sample).
    pub closed: Vec<bool>,
    /// Per component: whether every sample has degree 2 (1 at the two ends of an open chain).
    pub manifold: Vec<bool>,
}

impl Reconstruction {
    /// Builds the result from an edge list (pairs of ids below `n`, in any order, repeats allowed).
    pub fn from_edges(n: usize, mut pairs: Vec<[u32; 2]>) -> Reconstruction {
        for p in pairs.iter_mut() {
            if p[0] > p[1] {
                p.swap(0, 1);
            }
        }
        pairs.retain(|p| p[0] != p[1]);
        pairs.sort_unstable();
        pairs.dedup();
        let edges: Vec<u32> = pairs.iter().flat_map(|p| [p[0], p[1]]).collect();
        let (curves, closed, manifold) = assemble(n, &pairs);
        Reconstruction { edges, curves, closed, manifold }
    }

    /// Number of edges.
    pub fn edge_count(&self) -> usize {
        self.edges.len() / 2
    }

    /// Whether the edge `a`-`b` is in the result (a binary search: the edges are sorted).
    pub fn has_edge(&self, a: u32, b: u32) -> bool {
        let key = (a.min(b), a.max(b));
        let (mut lo, mut hi) = (0, self.edge_count());
        while lo < hi {
            let mid = (lo + hi) / 2;
            let e = (self.edges[2 * mid], self.edges[2 * mid + 1]);
            if e < key {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        lo < self.edge_count() && (self.edges[2 * lo], self.edges[2 * lo + 1]) == key
    }
}

/// Orders each connected component into a chain. A manifold component is a path or a cycle and is
/// listed in order; a non-manifold one (a sample of degree 3 or more) is listed by a depth-first
/// walk, which visits every sample once, and flagged.
fn assemble(n: usize, pairs: &[[u32; 2]]) -> (Vec<Vec<u32>>, Vec<bool>, Vec<bool>) {
    // Adjacency as compressed rows.
    let mut degree = vec![0u32; n];
    for p in pairs {
        degree[p[0] as usize] += 1;
        degree[p[1] as usize] += 1;
    }
    let mut start = vec![0usize; n + 1];
    for i in 0..n {
        start[i + 1] = start[i] + degree[i] as usize;
    }
    let mut fill = start.clone();
    let mut adjacent = vec![0u32; start[n]];
    for p in pairs {
        adjacent[fill[p[0] as usize]] = p[1];
        fill[p[0] as usize] += 1;
        adjacent[fill[p[1] as usize]] = p[0];
        fill[p[1] as usize] += 1;
    }
    for i in 0..n {
        adjacent[start[i]..start[i + 1]].sort_unstable();
    }
    let neighbours = |i: usize| &adjacent[start[i]..start[i + 1]];

    let mut component = vec![u32::MAX; n];
    let (mut curves, mut closed, mut manifold) = (Vec::new(), Vec::new(), Vec::new());
    // Components in order of their smallest sample id.
    for seed in 0..n {
        if component[seed] != u32::MAX || degree[seed] == 0 {
            continue;
        }
        // Collect the component.
        let id = curves.len() as u32;
        let mut members = vec![seed as u32];
        component[seed] = id;
        let mut k = 0;
        while k < members.len() {
            for &j in neighbours(members[k] as usize) {
                if component[j as usize] == u32::MAX {
                    component[j as usize] = id;
                    members.push(j);
                }
            }
            k += 1;
        }
        let edge_count: usize = members.iter().map(|&v| degree[v as usize] as usize).sum::<usize>() / 2;
        let ends: Vec<u32> = members.iter().copied().filter(|&v| degree[v as usize] == 1).collect();
        let max_degree = members.iter().map(|&v| degree[v as usize]).max().unwrap_or(0);
        let is_cycle = max_degree == 2 && ends.is_empty() && edge_count == members.len();
        let is_path = max_degree <= 2 && ends.len() == 2 && edge_count + 1 == members.len();
        let chain = if is_cycle || is_path {
            // Walk from the smallest end (or the smallest sample of a cycle, towards its smaller
            // neighbour).
            let first = if is_path {
                *ends.iter().min().unwrap_or(&members[0])
            } else {
                *members.iter().min().unwrap_or(&members[0])
            };
            let mut chain = vec![first];
            let mut prev = u32::MAX;
            let mut cur = first;
            loop {
                let next = neighbours(cur as usize).iter().copied().find(|&j| j != prev);
                match next {
                    Some(j) if j != first => {
                        chain.push(j);
                        prev = cur;
                        cur = j;
                    }
                    _ => break,
                }
                if chain.len() > members.len() {
                    break;
                }
            }
            chain
        } else {
            depth_first(seed as u32, &neighbours, members.len())
        };
        curves.push(chain);
        closed.push(is_cycle);
        manifold.push(is_cycle || is_path);
    }
    (curves, closed, manifold)
}

fn depth_first<'a>(seed: u32, neighbours: &impl Fn(usize) -> &'a [u32], size: usize) -> Vec<u32> {
    let mut order = Vec::with_capacity(size);
    let mut seen = std::collections::BTreeSet::new();
    let mut stack = vec![seed];
    while let Some(v) = stack.pop() {
        if !seen.insert(v) {
            continue;
        }
        order.push(v);
        for &j in neighbours(v as usize).iter().rev() {
            if !seen.contains(&j) {
                stack.push(j);
            }
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycles_paths_and_branches() {
        // A square 0-1-2-3, a path 4-5-6, a tee 7-8, 8-9, 8-10, an isolated 11.
        let r = Reconstruction::from_edges(
            12,
            vec![[1, 0], [1, 2], [2, 3], [3, 0], [5, 4], [5, 6], [7, 8], [8, 9], [10, 8], [2, 1]],
        );
        assert_eq!(r.edge_count(), 9);
        assert_eq!(r.curves, vec![vec![0, 1, 2, 3], vec![4, 5, 6], vec![7, 8, 9, 10]]);
        assert_eq!(r.closed, vec![true, false, false]);
        assert_eq!(r.manifold, vec![true, true, false]);
        assert!(r.has_edge(3, 2) && !r.has_edge(0, 2));
    }

    #[test]
    fn a_two_sample_component_is_an_open_path() {
        let r = Reconstruction::from_edges(3, vec![[2, 1]]);
        assert_eq!(r.curves, vec![vec![1, 2]]);
        assert_eq!((r.closed[0], r.manifold[0]), (false, true));
    }
}
