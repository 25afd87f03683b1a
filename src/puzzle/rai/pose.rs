//! Frame poses of `.g` files: `Q:`/`X:` as arrays, or transformation strings (`<t(..) d(..)>` in
//! the benchmark's dialect, `"t(..) d(..)"` in robotic 0.4's).

use nalgebra::{Isometry3, Quaternion, Translation3, Unit, UnitQuaternion, Vector3};

/// Reads a pose from an array: `[x y z]` or `[x y z qw qx qy qz]` (the quaternion is
/// normalised; all zeros is rejected).
pub fn from_array(v: &[f64]) -> Result<Isometry3<f64>, String> {
    if v.iter().any(|x| !x.is_finite()) {
        return Err(format!("pose has a non-finite number: {v:?}"));
    }
    match v.len() {
        3 => Ok(Isometry3::translation(v[0], v[1], v[2])),
        7 => Ok(Isometry3::from_parts(
            Translation3::new(v[0], v[1], v[2]),
            quaternion(v[3], v[4], v[5], v[6])?,
        )),
        n => Err(format!(
            "a pose array has 3 (x y z) or 7 (x y z qw qx qy qz) numbers, found {n}"
        )),
    }
}

fn quaternion(w: f64, x: f64, y: f64, z: f64) -> Result<UnitQuaternion<f64>, String> {
    let q = Quaternion::new(w, x, y, z);
    if q.norm() < 1e-9 {
        return Err("the quaternion is zero".into());
    }
    Ok(UnitQuaternion::from_quaternion(q))
}

/// Reads a transformation string (the inside of `<...>` or of quotes): a sequence of operations
/// applied left to right in the frame built so far, as RAI applies them:
/// `t(x y z)` translates (m); `d(deg ax ay az)` rotates by degrees about an axis;
/// `r(rad ax ay az)` likewise by radians; `q(w x y z)` rotates by a quaternion (normalised);
/// `E(roll pitch yaw)` rotates by Rx(roll) Ry(pitch) Rz(yaw) (radians, that order).
/// Any other operation is an error naming it (RAI itself warns and ignores the rest of the
/// string).
pub fn from_transform(s: &str) -> Result<Isometry3<f64>, String> {
    let mut pose = Isometry3::identity();
    let mut rest = s.trim();
    while !rest.is_empty() {
        let op = rest.chars().next().unwrap_or(' ');
        let after = rest[op.len_utf8()..].trim_start();
        let Some(inner) = after.strip_prefix('(') else {
            return Err(format!("expected '(' after '{op}' in '{s}'"));
        };
        let Some(close) = inner.find(')') else {
            return Err(format!("'(' not closed in '{s}'"));
        };
        let nums: Result<Vec<f64>, _> = inner[..close]
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .map(str::parse::<f64>)
            .collect();
        let nums =
            nums.map_err(|_| format!("'{op}(...)' holds something that is not a number in '{s}'"))?;
        if nums.iter().any(|x| !x.is_finite()) {
            return Err(format!("non-finite number in '{s}'"));
        }
        let step = match (op, nums.as_slice()) {
            ('t', [x, y, z]) => Isometry3::translation(*x, *y, *z),
            ('d', [deg, ax, ay, az]) => axis_angle(deg.to_radians(), [*ax, *ay, *az], s)?,
            ('r', [rad, ax, ay, az]) => axis_angle(*rad, [*ax, *ay, *az], s)?,
            ('E', [roll, pitch, yaw]) => {
                let about = |axis: Vector3<f64>, a: f64| {
                    UnitQuaternion::from_axis_angle(&Unit::new_normalize(axis), a)
                };
                let r = about(Vector3::x(), *roll)
                    * about(Vector3::y(), *pitch)
                    * about(Vector3::z(), *yaw);
                Isometry3::from_parts(Translation3::identity(), r)
            }
            ('q', [w, x, y, z]) => {
                Isometry3::from_parts(Translation3::identity(), quaternion(*w, *x, *y, *z)?)
            }
            ('t' | 'd' | 'r' | 'q' | 'E', _) => {
                return Err(format!(
                    "'{op}(...)' has the wrong number of values ({}) in '{s}'",
                    nums.len()
                ));
            }
            _ => {
                return Err(format!(
                    "unsupported transformation '{op}(..)' in '{s}' (t, d, r, q and E are read)"
                ));
            }
        };
        pose *= step;
        rest = inner[close + 1..].trim_start();
    }
    Ok(pose)
}

/// A rotation by `angle` radians about `axis` (any length but zero); `s` names the string.
fn axis_angle(angle: f64, axis: [f64; 3], s: &str) -> Result<Isometry3<f64>, String> {
    let axis = Vector3::from(axis);
    if axis.norm() < 1e-12 {
        return Err(format!("rotation axis is zero in '{s}'"));
    }
    Ok(Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Unit::new_normalize(axis), angle),
    ))
}

/// The planar part of a pose: (x, y, yaw). Errors when the frame is tilted so that its z axis is
/// not (anti-)parallel to the world's, which has no planar meaning.
pub fn planar(pose: &Isometry3<f64>) -> Result<(f64, f64, f64), String> {
    let r = pose.rotation.to_rotation_matrix();
    let m = r.matrix();
    let z = m.column(2);
    if z[0].abs() > 1e-6 || z[1].abs() > 1e-6 {
        return Err(
            "the frame is tilted: only rotations about the z axis have a planar meaning".into(),
        );
    }
    let yaw = m[(1, 0)].atan2(m[(0, 0)]);
    Ok((pose.translation.x, pose.translation.y, yaw))
}

/// A quaternion `[qw, qx, qy, qz]` for a rotation by `yaw` radians about z.
pub fn yaw_quaternion(yaw: f64) -> [f64; 4] {
    let (s, c) = (yaw / 2.0).sin_cos();
    [c, 0.0, 0.0, s]
}
