//! The loaded library is the version these bindings were written for.

#[test]
fn the_library_and_the_headers_agree() {
    assert_eq!(pidail::abi_version(), pidail::ABI_VERSION);
    assert_eq!(pidail::version_number(), pidail::VERSION_NUMBER);
    assert_eq!(pidail::version_string(), pidail::VERSION_STRING);
    let parts: Vec<u32> = pidail::version_string().split('.').map(|p| p.parse().unwrap()).collect();
    assert_eq!(parts.len(), 3);
    assert_eq!(parts[0] * 10000 + parts[1] * 100 + parts[2], pidail::version_number());
}
