//! Unit checks of `railwear::service::store::postgres` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

#[test]
fn passwords_are_redacted_from_urls() {
    assert_eq!(
        railwear::service::store::postgres::redact("postgres://u:secret@h:5432/db"),
        "postgres://u:***@h:5432/db"
    );
    assert_eq!(
        railwear::service::store::postgres::redact("postgres://h/db"),
        "postgres://h/db"
    );
    assert_eq!(
        railwear::service::store::postgres::redact("postgres://u@h/db"),
        "postgres://u@h/db"
    );
}
