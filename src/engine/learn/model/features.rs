//! Polynomial feature map Φ^P(x) of Section III-A: every monomial of the entries of x up to
//! degree P, ordered by degree and, within a degree, lexicographically:
//! (1, x1, x2, x1², x1·x2, x2², x1³, ...). Its length is p = C(n + P, P).

/// Precomputed monomial structure. Each term of degree d ≥ 1 is a term of degree d − 1 times
/// one input, so evaluating Φ costs one multiplication per term.
#[derive(Clone, Debug, PartialEq)]
pub struct PolynomialFeatures {
    inputs: usize,
    degree: usize,
    /// For term k ≥ 1: (index of the lower-degree term, index of the input multiplied in).
    recipe: Vec<(usize, usize)>,
    /// Exponent of each input in each term, row-major (terms × inputs).
    exponents: Vec<u32>,
}

impl PolynomialFeatures {
    /// Φ^P for `inputs` = n coordinates and `degree` = P: p = C(n + P, P) terms.
    pub fn new(inputs: usize, degree: usize) -> Self {
        // Monomials as non-decreasing lists of input indices; degree d lists in lexicographic
        // order give exactly the paper's order (x1², x1·x2, x2² for n = 2).
        let mut levels: Vec<Vec<Vec<usize>>> = vec![vec![vec![]]];
        for d in 1..=degree {
            let mut next = Vec::new();
            for mono in &levels[d - 1] {
                let start = mono.last().copied().unwrap_or(0);
                for var in start..inputs {
                    let mut m = mono.clone();
                    m.push(var);
                    next.push(m);
                }
            }
            next.sort();
            levels.push(next);
        }
        let all: Vec<Vec<usize>> = levels.into_iter().flatten().collect();
        let index_of = |mono: &[usize]| all.iter().position(|m| m.as_slice() == mono);
        let mut recipe = vec![(0, 0)];
        let mut exponents = vec![0u32; all.len() * inputs];
        for (k, mono) in all.iter().enumerate() {
            for &var in mono {
                exponents[k * inputs + var] += 1;
            }
            if k > 0 {
                let (last, lower) = mono
                    .split_last()
                    .expect("terms past the first have degree ≥ 1");
                let parent = index_of(lower).expect("every lower-degree monomial is listed");
                recipe.push((parent, *last));
            }
        }
        Self {
            inputs,
            degree,
            recipe,
            exponents,
        }
    }

    /// n, the dimension of x.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// P, the maximum degree.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// p, the number of terms.
    pub fn len(&self) -> usize {
        self.recipe.len()
    }

    /// Whether there are no terms, which never happens: the constant term is always there.
    pub fn is_empty(&self) -> bool {
        self.recipe.is_empty()
    }

    /// For each term k ≥ 1 (index 0 is a placeholder): the lower-degree term and the input
    /// whose product it is. The lower term always comes first.
    pub fn recipe(&self) -> &[(usize, usize)] {
        &self.recipe
    }

    /// Exponents of term `k`, one per input.
    pub fn exponents(&self, k: usize) -> &[u32] {
        &self.exponents[k * self.inputs..(k + 1) * self.inputs]
    }

    /// Writes Φ(x) into `out` (length p).
    #[inline]
    pub fn eval(&self, x: &[f64], out: &mut [f64]) {
        out[0] = 1.0;
        for (k, &(parent, var)) in self.recipe.iter().enumerate().skip(1) {
            out[k] = out[parent] * x[var];
        }
    }
}

/// C(n + P, P), the number of polynomial terms.
pub fn term_count(inputs: usize, degree: usize) -> usize {
    let mut c: usize = 1;
    for i in 1..=degree {
        c = c * (inputs + i) / i;
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_example_order_n2_p2() {
        let f = PolynomialFeatures::new(2, 2);
        let mut out = vec![0.0; f.len()];
        f.eval(&[2.0, 3.0], &mut out);
        // (1, x1, x2, x1², x1·x2, x2²)
        assert_eq!(out, vec![1.0, 2.0, 3.0, 4.0, 6.0, 9.0]);
    }

    #[test]
    fn cubic_order_n2() {
        let f = PolynomialFeatures::new(2, 3);
        let mut out = vec![0.0; f.len()];
        f.eval(&[2.0, 3.0], &mut out);
        assert_eq!(
            out,
            vec![1.0, 2.0, 3.0, 4.0, 6.0, 9.0, 8.0, 12.0, 18.0, 27.0]
        );
        assert_eq!(f.exponents(7), &[2, 1]);
    }

    #[test]
    fn one_input_is_powers() {
        let f = PolynomialFeatures::new(1, 5);
        let mut out = vec![0.0; f.len()];
        f.eval(&[-2.0], &mut out);
        assert_eq!(out, vec![1.0, -2.0, 4.0, -8.0, 16.0, -32.0]);
    }

    #[test]
    fn count_is_binomial() {
        for n in 1..=4 {
            for p in 0..=10 {
                assert_eq!(
                    PolynomialFeatures::new(n, p).len(),
                    term_count(n, p),
                    "n={n} P={p}"
                );
            }
        }
        assert_eq!(term_count(1, 3), 4);
        assert_eq!(term_count(2, 3), 10);
        assert_eq!(term_count(3, 2), 10);
    }

    #[test]
    fn terms_match_exponents_n3() {
        let f = PolynomialFeatures::new(3, 4);
        let x = [1.3, -0.7, 0.4];
        let mut out = vec![0.0; f.len()];
        f.eval(&x, &mut out);
        let mut last_degree = 0;
        for (k, value) in out.iter().enumerate() {
            let e = f.exponents(k);
            let expected: f64 = e
                .iter()
                .zip(&x)
                .map(|(&ei, xi)| xi.powi(ei as i32))
                .product();
            assert!((value - expected).abs() < 1e-12);
            let degree: u32 = e.iter().sum();
            assert!(degree >= last_degree, "terms are ordered by degree");
            last_degree = degree;
        }
    }
}
