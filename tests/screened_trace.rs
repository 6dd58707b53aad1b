//! `ScreenedBranch::trace` answers in the order it was asked, each distinct g solved once along
//! the branch in increasing g: the same roots as a sorted request, a repeated g the same root,
//! and a g past the fold an error in its own place.

use fvk_sce::continuum::screened_two_point::ScreenedBranch;

#[test]
fn trace_answers_in_the_order_asked() {
    let br = ScreenedBranch::new(1.0).unwrap();
    let sorted = br.trace(&[0.0, 0.3, 0.6]);
    let asked = [0.6, 0.0, 0.95, 0.3, 0.6];
    let traced = br.trace(&asked);
    assert_eq!(traced.len(), asked.len());
    for ((g, _), a) in traced.iter().zip(asked) {
        assert_eq!(g.to_bits(), a.to_bits());
    }
    let root = |i: usize| traced[i].1.as_ref().unwrap().constants;
    let same = |x: &fvk_sce::continuum::screened_two_point::ScreenedTwoPoint, g: f64| {
        let (_, r) = sorted.iter().find(|(h, _)| *h == g).unwrap();
        let r = r.as_ref().unwrap().constants;
        x.c.to_bits() == r.c.to_bits()
            && x.a.to_bits() == r.a.to_bits()
            && x.b.to_bits() == r.b.to_bits()
    };
    assert!(same(&root(0), 0.6) && same(&root(1), 0.0) && same(&root(3), 0.3));
    assert_eq!(root(4), root(0));
    // Past the fold (g ≈ 0.883) there is no root; the entries after it are still answered.
    assert!(traced[2].1.is_err());
}
