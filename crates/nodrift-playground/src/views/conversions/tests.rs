//! The conversions view's state: switching inputs, the paste box, links.

use super::*;

#[test]
fn switching_input_keeps_the_rotation() {
    let mut v = ConversionsView::default();
    let q0 = v.rotation().unwrap_or_default();
    for m in [
        Input::Matrix,
        Input::AxisAngle,
        Input::Quaternion,
        Input::Euler,
    ] {
        v.mode = m;
        let q = v.rotation().unwrap_or_default();
        assert!(
            nodrift::quat::angle_between(q0, q).unwrap_or(1.0) < 1e-5,
            "{m:?}"
        );
    }
}

#[test]
fn paste_parses_quaternions_and_matrices() {
    let mut v = ConversionsView {
        paste: "[0, 0, 0.7071068, 0.7071068]".to_owned(),
        ..Default::default()
    };
    v.apply_paste();
    assert_eq!(v.mode, Input::Quaternion);
    v.paste = "0 1 0  -1 0 0  0 0 1".to_owned();
    v.apply_paste();
    assert_eq!(v.mode, Input::Matrix);
    let q = v.rotation().unwrap_or_default();
    assert!(
        nodrift::quat::angle_between(q, Quat::from_rotation_z(core::f32::consts::FRAC_PI_2))
            .unwrap_or(1.0)
            < 1e-6
    );
    v.paste = "1 2".to_owned();
    v.apply_paste();
    assert!(v.paste_error.is_some());
}

#[test]
fn a_refused_paste_keeps_the_fields_and_the_link_clean() {
    let mut v = ConversionsView::default();
    let before = v.params();
    v.paste = "NaN, 0, 0, 1".to_owned();
    v.apply_paste();
    assert!(
        v.paste_error.as_deref().is_some_and(|e| e.contains("NaN")),
        "{:?}",
        v.paste_error
    );
    assert_eq!(v.params(), before);
    assert!(v.rotation().is_ok());
}

#[test]
fn nine_and_sixteen_numbers_of_a_mirror_both_go_to_the_fields_with_stale_outputs() {
    for text in [
        "-1 0 0  0 1 0  0 0 1",
        "-1 0 0 0  0 1 0 0  0 0 1 0  4 5 6 1",
    ] {
        let mut v = ConversionsView::default();
        let q0 = v.rotation().unwrap_or_else(|e| panic!("{e}"));
        v.last_valid = q0;
        v.paste = text.to_owned();
        v.apply_paste();
        assert_eq!(v.paste_error, None, "{text}");
        assert_eq!(v.mode, Input::Matrix);
        assert!(
            matches!(v.rotation(), Err(nodrift::Error::Reflection { .. })),
            "{text}"
        );
        let state = v.hook_state();
        let get = |k: &str| state.iter().find(|(n, _)| *n == k).map(|x| x.1);
        assert_eq!(get("stale"), Some(1.0));
        assert_eq!(
            get("qw"),
            Some(f64::from(q0.w)),
            "the outputs show the last valid rotation"
        );
    }
}

#[test]
fn hostile_links_land_inside_the_limits_and_round_trip() {
    for hash in [
        "#conversions?input=quat&q=inf,0,0,1",
        "#conversions?input=quat&q=3e38,0,0,1e-30",
        "#conversions?input=matrix&m=1e-7,0,0,0,1e-7,0,0,0,1e-7",
        "#conversions?input=matrix&m=0,0,0,0,0,0,0,0,0",
        "#conversions?input=matrix&m=1,0,0,0,1,0,0,0,1&t=1e-30,2,3e20&bottom=0,0,0,2",
        "#conversions?input=axisangle&axis=0,0,0&angle=1e30",
        "#conversions?input=euler&order=XYZ&angles=1e30,-1e-30,179.99998",
    ] {
        let mut v = ConversionsView::default();
        v.apply(&crate::route::Route::parse(hash).params);
        let link = v.route().format();
        assert!(!link.contains("inf") && !link.contains("NaN"), "{link}");
        let mut w = ConversionsView::default();
        w.apply(&crate::route::Route::parse(&link).params);
        assert_eq!(w.params(), v.params(), "{hash} -> {link}");
        assert_eq!(w.matrix, v.matrix);
        assert_eq!(w.rotation().is_ok(), v.rotation().is_ok(), "{link}");
        assert!(w.notes.0.is_empty(), "{link}: {:?}", w.notes);
    }
    // The tiny matrix is a scaled rotation, not a singular one, after the round trip.
    let mut v = ConversionsView::default();
    v.apply(
        &crate::route::Route::parse("#conversions?input=matrix&m=1e-7,0,0,0,1e-7,0,0,0,1e-7")
            .params,
    );
    assert!(v.rotation().is_ok());
    assert!(v.params().raw("m").is_some_and(|m| m.starts_with("1e-7,")));
}

#[test]
fn a_link_on_an_open_view_gives_what_a_fresh_load_gives() {
    let mut open = ConversionsView::default();
    open.apply(
        &crate::route::Route::parse(
            "#conversions?input=matrix&m=0,1,0,-1,0,0,0,0,1&t=1,2,3&order=XYZ",
        )
        .params,
    );
    open.apply(&crate::route::Route::parse("#conversions?input=matrix").params);
    let mut fresh = ConversionsView::default();
    fresh.apply(&crate::route::Route::parse("#conversions?input=matrix").params);
    assert_eq!(open.params(), fresh.params());
    assert_eq!(open.matrix, fresh.matrix);
}

#[test]
fn hash_round_trip() {
    let mut v = ConversionsView::default();
    let mut p = Params::default();
    p.push("input", "quat");
    p.push("q", "0,0,1,0");
    v.apply(&p);
    assert_eq!(v.mode, Input::Quaternion);
    assert_eq!(v.params().raw("q"), Some("0,0,1,0"));
    assert!(v.notes.0.is_empty());
}
