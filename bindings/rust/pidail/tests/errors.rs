//! Errors carry the library's status and its message naming the argument.

use pidail::{Env, Error, KMeans, Matrix, Policy, Status};

#[test]
fn an_unknown_environment_is_not_found_and_the_message_lists_the_ids() {
    let e = Env::make("CartPole-v0", None).unwrap_err();
    assert_eq!(e.status, Status::NotFound);
    assert!(e.message.contains("CartPole-v0"), "{}", e.message);
    assert!(e.message.contains("CartPole-v1"), "the valid ids are listed: {}", e.message);
    assert!(e.message.starts_with("pidail_env_make"), "{}", e.message);
}

#[test]
fn a_bad_option_value_is_an_invalid_argument_naming_the_option() {
    let e = Env::make("CartPole-v1", Some("max_episode_steps=-3")).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("max_episode_steps"), "{}", e.message);
}

#[test]
fn a_bad_def_field_is_named_with_its_value() {
    let points = [0.0f32, 1.0, 2.0, 3.0];
    let x = Matrix::row_major(&points, 2, 2).unwrap();
    let e = pidail::kmeans(&x, &KMeans { k: 0, ..Default::default() }).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("k is 0"), "{}", e.message);
    let e = pidail::kmeans(&x, &KMeans { k: 3, ..Default::default() }).unwrap_err();
    assert!(e.message.contains("k is 3"), "{}", e.message);
}

#[test]
fn display_shows_message_status_and_code() {
    let e = Policy::expert("Pong-v5", None).unwrap_err();
    let text = e.to_string();
    assert!(text.contains(&e.message));
    assert!(text.contains("(not found, -9)"), "{}", text);
    let boxed: Box<dyn std::error::Error> = Box::new(e);
    assert!(boxed.to_string().contains("Pong-v5"));
}

#[test]
fn status_codes_round_trip_and_have_the_library_descriptions() {
    for code in -13..=-1 {
        let status = Status::from_code(code).unwrap();
        assert_eq!(status.code(), code);
        assert!(!matches!(status, Status::Unknown(_)), "{} is a known code", code);
    }
    assert_eq!(Status::from_code(0), None);
    assert_eq!(Status::from_code(-99), Some(Status::Unknown(-99)));
    assert_eq!(Status::InvalidArgument.description(), "invalid argument");
    assert_eq!(Status::Unknown(-99).description(), "unknown status");
    assert_eq!(Status::Cancelled.to_string(), Status::Cancelled.description());
}

#[test]
fn the_last_error_message_is_the_failed_call_s_until_cleared() {
    let e = Env::make("NoSuchEnv-v0", None).unwrap_err();
    assert_eq!(pidail::last_error_message(), e.message);
    pidail::clear_error();
    assert_eq!(pidail::last_error_message(), "");
}

#[test]
fn errors_found_before_the_call_name_the_argument_too() {
    let e = Env::make("Cart\0Pole", None).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert_eq!(e.message, "id has a NUL byte at 4");
    let e: Error = Error::new(Status::Io, "");
    assert_eq!(e.to_string(), format!("{} (-7)", Status::Io.description()));
}
