//! Unit checks of `railwear::service::extract` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::service::extract::*;

#[test]
fn json_content_types() {
    assert!(is_json("application/json"));
    assert!(is_json("Application/JSON; charset=utf-8"));
    assert!(is_json("application/merge-patch+json"));
    assert!(!is_json("text/plain"));
    assert!(!is_json(""));
}

#[test]
fn pages_check_their_limit_and_cursor() {
    assert_eq!(
        Page::parse(None, None, 20, 100).ok(),
        Some(Page {
            limit: 20,
            cursor: None
        })
    );
    assert_eq!(
        Page::parse(Some(5), Some("42"), 20, 100).ok(),
        Some(Page {
            limit: 5,
            cursor: Some(42)
        })
    );
    assert!(Page::parse(Some(0), None, 20, 100).is_err());
    assert!(Page::parse(Some(101), None, 20, 100).is_err());
    assert!(Page::parse(None, Some("-1"), 20, 100).is_err());
    assert!(Page::parse(None, Some("abc"), 20, 100).is_err());
    let p = Page::parse(Some(2), None, 20, 100).expect("page");
    assert_eq!(p.next_cursor(&[3, 7], |v| *v), Some("7".to_string()));
    assert_eq!(p.next_cursor(&[3], |v| *v), None);
}
