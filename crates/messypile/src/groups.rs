//! Lists of indices grouped by a key, in two allocations (compressed
//! sparse rows): the rows of each item, the members of each component.
//! A `Vec<Vec<usize>>` of the same lists makes one allocation per key,
//! and the solver builds such lists every round for every component
//! (a 52-card scatter has dozens: their allocations were a fifth of its
//! layout's instructions).

/// Index lists `0..keys`, each in the order its entries were given.
#[derive(Clone, Debug, Default)]
pub(crate) struct Groups {
    /// Where each key's list starts in `ids` (`keys + 1` entries).
    start: Vec<usize>,
    ids: Vec<usize>,
}

impl Groups {
    /// Groups the `(key, id)` pairs that `pairs` yields (it is called
    /// twice: once to count, once to fill); within a key the ids keep the
    /// order they come in. Every key must be below `keys`.
    pub(crate) fn new<I: Iterator<Item = (usize, usize)>>(keys: usize, pairs: impl Fn() -> I) -> Self {
        let mut start = vec![0usize; keys + 1];
        for (k, _) in pairs() {
            start[k + 1] += 1;
        }
        for k in 0..keys {
            start[k + 1] += start[k];
        }
        let mut fill = start.clone();
        let mut ids = vec![0usize; start[keys]];
        for (k, id) in pairs() {
            ids[fill[k]] = id;
            fill[k] += 1;
        }
        Self { start, ids }
    }

    /// The ids of key `k`, in the order given.
    pub(crate) fn of(&self, k: usize) -> &[usize] {
        &self.ids[self.start[k]..self.start[k + 1]]
    }
}

#[cfg(test)]
mod tests {
    use super::Groups;

    #[test]
    fn keeps_the_order_within_each_key_and_leaves_empty_keys_empty() {
        let pairs = [(2, 10), (0, 11), (2, 12), (0, 13), (2, 14)];
        let g = Groups::new(4, || pairs.iter().copied());
        assert_eq!(g.of(0), &[11, 13]);
        assert_eq!(g.of(1), &[] as &[usize]);
        assert_eq!(g.of(2), &[10, 12, 14]);
        assert_eq!(g.of(3), &[] as &[usize]);
    }
}
