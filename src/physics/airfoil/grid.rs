//! Bilinear interpolation on a rectilinear (alpha, Mach) grid, with the interval search
//! precomputed at load time.
//!
//! Linear in each direction (bilinear on each cell): continuous everywhere, exact at the nodes,
//! with an error at most h^2/8 max|f''| along each axis between them (h the node spacing).
//! Chosen over a monotone cubic for its cost (four table values and three multiply-adds per
//! coefficient) and because it cannot overshoot a measured table near stall.

/// One axis: strictly increasing nodes and a uniform index map, so that finding the interval
/// of a query costs one multiplication and at most a step or two, however uneven the nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    nodes: Vec<f64>,
    /// 1 / bin width of the index map.
    inv_bin: f64,
    /// For each bin of width <= the smallest node spacing, the interval holding its left end.
    map: Vec<u32>,
}

/// The most bins an index map may have (a table with a tiny node spacing falls back to
/// walking from the nearest bin, still exact).
const MAX_BINS: usize = 1 << 16;

impl Axis {
    /// An axis over `nodes` (strictly increasing, at least one; the reader checks).
    pub fn new(nodes: Vec<f64>) -> Axis {
        assert!(!nodes.is_empty() && nodes.windows(2).all(|w| w[0] < w[1]));
        let n = nodes.len();
        if n == 1 {
            return Axis {
                nodes,
                inv_bin: 0.0,
                map: vec![0],
            };
        }
        let span = nodes[n - 1] - nodes[0];
        let min_step = nodes
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let bins = ((span / min_step).ceil() as usize).clamp(1, MAX_BINS);
        let inv_bin = bins as f64 / span;
        let mut map = Vec::with_capacity(bins + 1);
        let mut i = 0usize;
        for k in 0..=bins {
            let x = nodes[0] + k as f64 / inv_bin;
            while i + 2 < n && x >= nodes[i + 1] {
                i += 1;
            }
            map.push(i as u32);
        }
        Axis {
            nodes,
            inv_bin,
            map,
        }
    }

    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The interval (i, i + 1) holding `x` clamped to the axis, and the fraction t in [0, 1]
    /// of the way from node i to node i + 1 (t = 0 at node i, exactly 1 at node i + 1). A
    /// single-node axis gives (0, 0.0). NaN gives t = NaN.
    #[inline]
    pub fn locate(&self, x: f64) -> (usize, f64) {
        let n = self.nodes.len();
        if n == 1 {
            return (0, 0.0);
        }
        let (lo, hi) = (self.nodes[0], self.nodes[n - 1]);
        let x = x.clamp(lo, hi);
        let k = (((x - lo) * self.inv_bin) as usize).min(self.map.len() - 1);
        let mut i = self.map[k] as usize;
        // The bin may start left of node i + 1 and reach past it; with the smallest spacing
        // as bin width one step suffices, a capped map may need more.
        while i + 2 < n && x > self.nodes[i + 1] {
            i += 1;
        }
        while i > 0 && x < self.nodes[i] {
            i -= 1;
        }
        let (a, b) = (self.nodes[i], self.nodes[i + 1]);
        (i, (x - a) / (b - a))
    }
}

/// A coefficient over (alpha, Mach), bilinear.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    alpha: Axis,
    mach: Axis,
    /// values[i * n_mach + j]
    values: Vec<f64>,
}

impl Grid {
    /// A grid over `alpha` (any unit; the caller queries in the same) and `mach` nodes with
    /// `values[i * mach.len() + j]`.
    pub fn new(alpha: Vec<f64>, mach: Vec<f64>, values: Vec<f64>) -> Grid {
        assert_eq!(values.len(), alpha.len() * mach.len());
        Grid {
            alpha: Axis::new(alpha),
            mach: Axis::new(mach),
            values,
        }
    }

    pub fn mach_range(&self) -> (f64, f64) {
        let m = self.mach.nodes();
        (m[0], m[m.len() - 1])
    }

    /// The interpolated value at (`alpha`, `mach`), both clamped to the grid.
    #[inline]
    pub fn at(&self, alpha: f64, mach: f64) -> f64 {
        let (i, ta) = self.alpha.locate(alpha);
        let (j, tm) = self.mach.locate(mach);
        let nm = self.mach.nodes.len();
        let j1 = (j + 1).min(nm - 1);
        let v = &self.values;
        let row0 = i * nm;
        let row1 = row0 + nm;
        // (1 - t) a + t b: exactly a at t = 0 and b at t = 1.
        let lerp = |a: f64, b: f64, t: f64| (1.0 - t) * a + t * b;
        let lo = lerp(v[row0 + j], v[row1 + j], ta);
        let hi = lerp(v[row0 + j1], v[row1 + j1], ta);
        lerp(lo, hi, tm)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locate_finds_the_interval_on_uneven_nodes() {
        let nodes = vec![-180.0, -20.0, -1.5, 0.0, 0.25, 1.0, 20.0, 180.0];
        let axis = Axis::new(nodes.clone());
        for k in 0..=36_000 {
            let x = -180.0 + 0.01 * k as f64;
            let (i, t) = axis.locate(x);
            assert!(nodes[i] <= x && x <= nodes[i + 1], "x {x}: interval {i}");
            assert!((0.0..=1.0).contains(&t));
        }
        // Clamped outside; exact fractions at nodes.
        assert_eq!(axis.locate(-200.0), (0, 0.0));
        assert_eq!(axis.locate(500.0), (6, 1.0));
        let at_node = axis.locate(0.25);
        assert!(at_node == (3, 1.0) || at_node == (4, 0.0), "{at_node:?}");
    }

    #[test]
    fn bilinear_is_exact_at_nodes_and_for_bilinear_functions() {
        let alpha = vec![-180.0, -10.0, 0.0, 3.0, 180.0];
        let mach = vec![0.0, 0.5, 0.8];
        let f = |a: f64, m: f64| 0.1 + 0.01 * a - 0.3 * m + 0.02 * a * m;
        let values: Vec<f64> = alpha
            .iter()
            .flat_map(|&a| mach.iter().map(move |&m| f(a, m)))
            .collect();
        let g = Grid::new(alpha.clone(), mach.clone(), values.clone());
        for (i, &a) in alpha.iter().enumerate() {
            for (j, &m) in mach.iter().enumerate() {
                assert_eq!(g.at(a, m), values[i * 3 + j]);
            }
        }
        for (a, m) in [(-50.0, 0.3), (1.7, 0.71), (100.0, 0.05)] {
            assert!((g.at(a, m) - f(a, m)).abs() < 1e-12);
        }
        // Clamped in Mach: beyond the last Mach number the value of the last.
        assert_eq!(g.at(3.0, 0.95), g.at(3.0, 0.8));
        assert_eq!(g.at(3.0, -0.1), g.at(3.0, 0.0));
    }
}
