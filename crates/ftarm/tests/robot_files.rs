//! Robot JSON: presets load, validation names the offending field, specs round-trip.

use ftarm::model::presets::{PRESETS, preset};
use ftarm::model::robot::Robot;
use ftarm::model::spec::RobotSpec;

fn err(json: &str) -> String {
    Robot::from_json(json, "r.json")
        .expect_err("invalid")
        .to_string()
}

#[test]
fn presets_load_and_round_trip() {
    for p in PRESETS {
        let r = preset(p.key).expect("preset loads");
        // The planar 3R of the failure-tolerant workspace papers; the others are 7-joint arms.
        assert_eq!(
            r.dof(),
            if p.key == "planar3r" { 3 } else { 7 },
            "{}",
            p.key
        );
        let again = Robot::from_json(&r.spec().to_json(), "again").expect("round trip");
        assert_eq!(again, r);
    }
    assert!(preset("PA10").is_some(), "names are case-insensitive");
    assert!(preset("pa-11").is_none());
}

#[test]
fn validation_names_the_field() {
    let joint = r#"{"alpha_deg":0,"a":1,"d":0}"#;
    assert!(
        err(&format!(r#"{{"name":"x","joints":[{joint}]}}"#))
            .contains("joints: a robot needs 2 to 32 joints, got 1")
    );
    let many = vec![joint; 33].join(",");
    assert!(err(&format!(r#"{{"name":"x","joints":[{many}]}}"#)).contains("got 33"));
    assert!(
        err(&format!(
            r#"{{"name":"x","joints":[{joint},{joint}],"home_deg":[0]}}"#
        ))
        .contains("home_deg: has 1 angles")
    );
    assert!(err(&format!(
        r#"{{"name":"x","joints":[{joint},{{"alpha_deg":0,"a":1,"d":0,"limits_deg":[10,-10]}}]}}"#
    ))
    .contains("joints[1] (joint 2).limits_deg: minimum 10° must be below maximum -10°"));
    assert!(err(&format!(
        r#"{{"name":"x","joints":[{joint},{{"alpha_deg":0,"a":1,"d":0,"limits_deg":[-10,10]}}],"home_deg":[0,20]}}"#
    ))
    .contains("home_deg[1] (joint 2): 20° is outside the joint limits"));
    assert!(
        err(&format!(
            r#"{{"name":"x","joints":[{joint},{joint}],"tool":{{"position":[0,0,1e9]}}}}"#
        ))
        .contains("tool.position[2]")
    );
    assert!(
        err(&format!(
            r#"{{"name":"x","convention":"craig","joints":[{joint},{joint}]}}"#
        ))
        .contains("unknown variant `craig`")
    );
    assert!(
        err(r#"{"name":"x","joints":[{"alpha_deg":1e999,"a":1,"d":0}]}"#)
            .contains("r.json: joints[0].alpha_deg: invalid robot JSON: number out of range")
    );
    assert!(err(r#"{"joints":[]}"#).contains("missing field `name`"));
    let huge = format!(r#"{{"name":"{}","joints":[]}}"#, "x".repeat(1 << 20));
    assert!(err(&huge).contains("limited to 1048576 bytes"));
}

#[test]
fn optional_fields_default() {
    let spec = RobotSpec::from_json(
        r#"{"name":"two","joints":[{"alpha_deg":0,"a":1,"d":0},{"alpha_deg":0,"a":1,"d":0}]}"#,
        "two",
    )
    .expect("parses");
    let r = Robot::new(spec).expect("valid");
    assert_eq!(r.home(), &[0.0, 0.0]);
    assert_eq!(r.convention(), ftarm::model::dh::Convention::Standard);
    assert_eq!(r.tool().norm(), 0.0);
}
