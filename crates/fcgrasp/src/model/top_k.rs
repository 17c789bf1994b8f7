//! The best K candidates of a search, kept sorted best first.

use std::cmp::Ordering;

use crate::model::Ranked;

/// The best `k` candidates seen so far, best first, under [`Ranked::rank_cmp`].
///
/// Workers each fill one and [`TopK::merge`] them; because the order is total, the result does
/// not depend on how the candidates were split or visited.
#[derive(Clone, Debug)]
pub(crate) struct TopK<C> {
    k: usize,
    items: Vec<C>,
}

impl<C: Ranked> TopK<C> {
    pub fn new(k: usize) -> TopK<C> {
        TopK {
            k,
            items: Vec::with_capacity(k.min(1024) + 1),
        }
    }

    /// The K-th best smaller width so far, or −∞ while fewer than K are held.
    pub fn threshold(&self) -> f64 {
        self.kth()
            .map_or(f64::NEG_INFINITY, |c| c.rank_key().min_width)
    }

    /// The K-th best candidate, once K are held.
    pub fn kth(&self) -> Option<&C> {
        if self.items.len() < self.k {
            None
        } else {
            self.items.last()
        }
    }

    /// Whether `c` would enter the list.
    pub fn accepts(&self, c: &C) -> bool {
        self.k > 0
            && self
                .kth()
                .is_none_or(|worst| c.rank_cmp(worst) == Ordering::Less)
    }

    /// Inserts `c` if it ranks among the best K. Of candidates that report the same grasp
    /// ([`Ranked::same_grasp`]) only the best ranked is kept.
    pub fn push(&mut self, c: C) {
        if !self.accepts(&c) {
            return;
        }
        if C::MAY_REPEAT {
            if let Some(at) = self.items.iter().position(|x| x.same_grasp(&c)) {
                if self.items[at].rank_cmp(&c) != Ordering::Greater {
                    return;
                }
                self.items.remove(at);
            }
        }
        if self.items.len() == self.k {
            self.items.pop();
        }
        let at = self
            .items
            .partition_point(|x| x.rank_cmp(&c) == Ordering::Less);
        self.items.insert(at, c);
    }

    pub fn merge(mut self, other: TopK<C>) -> TopK<C> {
        for c in other.items {
            self.push(c);
        }
        self
    }

    pub fn into_sorted(self) -> Vec<C> {
        self.items
    }
}
