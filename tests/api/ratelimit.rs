//! Unit checks of `railwear::service::ratelimit` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::service::ratelimit::*;
use std::net::IpAddr;
use std::net::Ipv4Addr;

#[test]
fn a_client_gets_its_burst_then_waits_and_others_are_not_affected() {
    let limits = ClientLimits::new(3, 60);
    let a = IpAddr::V4(Ipv4Addr::new(10, 0, 0, 1));
    let b = IpAddr::V4(Ipv4Addr::new(10, 0, 0, 2));
    for _ in 0..3 {
        assert_eq!(limits.check(a), Ok(()));
    }
    // 60 a minute: the next token comes within a second.
    assert_eq!(limits.check(a), Err(1));
    assert_eq!(limits.check(b), Ok(()));
}

#[test]
fn ipv6_clients_are_keyed_by_their_64_and_mapped_v4_as_v4() {
    let one: IpAddr = "2001:db8:1:2::1".parse().expect("v6");
    let two: IpAddr = "2001:db8:1:2:ffff::9".parse().expect("v6");
    assert_eq!(client_key(one), client_key(two));
    let mapped: IpAddr = "::ffff:192.0.2.7".parse().expect("mapped");
    assert_eq!(
        client_key(mapped),
        "192.0.2.7".parse::<IpAddr>().expect("v4")
    );
}

#[test]
fn a_zero_burst_turns_the_limit_off() {
    let limits = ClientLimits::new(0, 60);
    let a = IpAddr::V4(Ipv4Addr::LOCALHOST);
    for _ in 0..1000 {
        assert_eq!(limits.check(a), Ok(()));
    }
}
