//! Plain-text tables: aligned columns separated by two spaces.

/// One table row: each cell padded to its column's width, text columns (`left[i]`) left-aligned,
/// numeric ones right-aligned, trailing spaces trimmed.
pub fn align_row(cells: &[&str], widths: &[usize], left: &[bool]) -> String {
    let mut s = String::new();
    for (i, cell) in cells.iter().enumerate() {
        let pad = widths[i].saturating_sub(cell.chars().count());
        if i > 0 {
            s.push_str("  ");
        }
        if left[i] {
            s.push_str(cell);
            s.extend(std::iter::repeat_n(' ', pad));
        } else {
            s.extend(std::iter::repeat_n(' ', pad));
            s.push_str(cell);
        }
    }
    s.trim_end().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alignment() {
        let row = align_row(&["1", "squeeze", "2.5"], &[3, 8, 4], &[false, true, false]);
        assert_eq!(row, "  1  squeeze    2.5");
        assert_eq!(align_row(&["a", ""], &[2, 3], &[true, true]), "a");
    }
}
