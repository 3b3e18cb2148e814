//! What viewers draw, as the Foxglove SDK's well-known messages: the robots and the zero
//! contour as a `foxglove.SceneUpdate`, the field as a `foxglove.Grid`, both protobuf. One
//! [`SceneBuilder`] per recording keeps its messages and refills them in place, so a warmed-up
//! recording allocates nothing per scene.
//!
//! Robots are drawn compactly: one triangle list for the whole swarm, each robot a triangle of
//! its footprint (length along the heading, width across) pointing where it heads (a point
//! mass where it moves). Its vertices are rounded to 1/1024 m (about a millimetre), ample for
//! drawing, which leaves most of each double's bits zero so that the chunks compress; the
//! exact poses are on `/truth/poses`.

use foxglove::Encode as _;
use foxglove::bytes::Bytes;
use foxglove::messages::{
    Color, Grid, LinePrimitive, PackedElementField, Point3, Pose, Quaternion, SceneEntity,
    SceneUpdate, Timestamp, TriangleListPrimitive, Vector2, Vector3, line_primitive,
    packed_element_field,
};
use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::implicit::ImplicitFunction;
use isoswarm_core::sim::Truth;

use crate::record::{FRAME_ID, RobotGlyph};

/// The robots' colour (a clear blue on Foxglove's dark and light backgrounds).
const ROBOT_COLOR: [f64; 4] = [0.2, 0.55, 0.95, 1.0];
/// The zero contour's colour.
const CONTOUR_COLOR: [f64; 4] = [0.1, 0.8, 0.3, 1.0];
/// Below this speed (m/s) a point mass keeps the last direction it moved in.
const STILL: f64 = 1e-3;

/// A schema as stored in an MCAP file and advertised to a live viewer.
#[derive(Debug, Clone, PartialEq)]
pub struct SchemaSpec {
    /// Fully-qualified message name.
    pub name: String,
    /// Schema encoding (`protobuf`, `jsonschema`).
    pub encoding: String,
    /// The schema itself (a serialised `FileDescriptorSet` for protobuf).
    pub data: Vec<u8>,
}

fn schema_of<T: foxglove::Encode>() -> SchemaSpec {
    let s = T::get_schema().expect("the SDK's well-known types carry their schema");
    SchemaSpec {
        name: s.name,
        encoding: s.encoding,
        data: s.data.into_owned(),
    }
}

/// The `foxglove.SceneUpdate` schema (protobuf), from the SDK.
pub fn scene_update_schema() -> SchemaSpec {
    schema_of::<SceneUpdate>()
}

/// The `foxglove.Grid` schema (protobuf), from the SDK.
pub fn grid_schema() -> SchemaSpec {
    schema_of::<Grid>()
}

fn color([r, g, b, a]: [f64; 4]) -> Option<Color> {
    Some(Color { r, g, b, a })
}

/// A timestamp of simulated time `ns` (saturating at the protocol's `u32` seconds).
pub fn timestamp(ns: u64) -> Timestamp {
    let sec = u32::try_from(ns / 1_000_000_000).unwrap_or(u32::MAX);
    Timestamp::new(sec, (ns % 1_000_000_000) as u32)
}

fn identity_pose(z: f64) -> Option<Pose> {
    Some(Pose {
        position: Some(Vector3 { x: 0.0, y: 0.0, z }),
        orientation: Some(Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }),
    })
}

fn entity(id: &str) -> SceneEntity {
    SceneEntity {
        frame_id: FRAME_ID.into(),
        id: id.into(),
        ..Default::default()
    }
}

/// Drawing resolution of robot vertices (m): a power of two, so the rounding is exact.
const VERTEX_STEP: f64 = 1.0 / 1024.0;

/// `v` on the drawing grid: enough to draw, and cheap to compress.
fn quantised(v: f64) -> f64 {
    if v.is_finite() {
        (v / VERTEX_STEP).round() * VERTEX_STEP
    } else {
        0.0
    }
}

/// Builds and encodes the scene and grid messages of one recording.
#[derive(Debug, Clone)]
pub struct SceneBuilder {
    /// The robots' update (one entity `robots`, one triangle list), refilled per message.
    robots: SceneUpdate,
    /// The robot triangle in the body frame: tip, left and right rear corners (m).
    triangle: [[f64; 2]; 3],
    /// Whether headings follow the velocity (point masses) rather than the pose.
    heading_from_velocity: bool,
    /// A point mass's last direction of motion (rad), per slot.
    last_heading: Vec<f64>,
}

impl SceneBuilder {
    /// A builder for robots drawn as `glyph`.
    pub fn new(glyph: RobotGlyph) -> Self {
        let (length, width, from_velocity) = match glyph {
            RobotGlyph::Sphere { diameter } => (diameter, diameter, true),
            RobotGlyph::Box { length, width, .. } => (length, width, false),
        };
        let mut e = entity("robots");
        e.triangles.push(TriangleListPrimitive {
            pose: identity_pose(0.0),
            points: Vec::new(),
            color: color(ROBOT_COLOR),
            colors: Vec::new(),
            indices: Vec::new(),
        });
        Self {
            robots: SceneUpdate {
                deletions: Vec::new(),
                entities: vec![e],
            },
            triangle: [
                [0.5 * length, 0.0],
                [-0.5 * length, 0.5 * width],
                [-0.5 * length, -0.5 * width],
            ],
            heading_from_velocity: from_velocity,
            last_heading: Vec::new(),
        }
    }

    /// Encodes the active robots of `truth` at `ns` into `buf` (cleared first).
    pub fn encode_robots(&mut self, ns: u64, truth: &Truth<'_>, buf: &mut Vec<u8>) {
        let n = truth.x.len();
        self.last_heading.resize(n, 0.0);
        let e = &mut self.robots.entities[0];
        e.timestamp = Some(timestamp(ns));
        let points = &mut e.triangles[0].points;
        points.clear();
        for i in 0..n {
            if !truth.active.get(i).copied().unwrap_or(false) {
                continue;
            }
            let heading = if self.heading_from_velocity {
                let (vx, vy) = (truth.vx[i], truth.vy[i]);
                if vx.hypot(vy) >= STILL {
                    self.last_heading[i] = vy.atan2(vx);
                }
                self.last_heading[i]
            } else {
                truth.theta[i]
            };
            let (s, c) = heading.sin_cos();
            let (x, y) = (truth.x[i], truth.y[i]);
            for [bx, by] in self.triangle {
                points.push(Point3 {
                    x: quantised(x + c * bx - s * by),
                    y: quantised(y + s * bx + c * by),
                    z: 0.0,
                });
            }
        }
        buf.clear();
        self.robots
            .encode(buf)
            .expect("a Vec grows to hold any message");
    }
}

/// A line through `points` in the plane, at height `z` (m), `thickness` m wide.
fn line(
    points: &[[f64; 2]],
    kind: line_primitive::Type,
    z: f64,
    thickness: f64,
    rgba: [f64; 4],
) -> LinePrimitive {
    LinePrimitive {
        r#type: kind as i32,
        pose: identity_pose(z),
        thickness,
        scale_invariant: false,
        points: points
            .iter()
            .map(|p| Point3 {
                x: p[0],
                y: p[1],
                z: 0.0,
            })
            .collect(),
        color: color(rgba),
        colors: Vec::new(),
        indices: Vec::new(),
    }
}

/// Encodes the zero contour (entity `contour`, a line per piece, closed pieces as loops) at
/// `ns` into `buf` (cleared first).
pub fn encode_contour(ns: u64, contour: &ZeroContour, buf: &mut Vec<u8>) {
    let mut e = entity("contour");
    e.timestamp = Some(timestamp(ns));
    e.lines = contour
        .pieces
        .iter()
        .map(|piece| {
            let kind = if piece.closed {
                line_primitive::Type::LineLoop
            } else {
                line_primitive::Type::LineStrip
            };
            line(&piece.points, kind, 0.01, 0.04, CONTOUR_COLOR)
        })
        .collect();
    let update = SceneUpdate {
        deletions: Vec::new(),
        entities: vec![e],
    };
    buf.clear();
    update.encode(buf).expect("a Vec grows to hold any message");
}

/// The colour of outlines being drawn in a viewer.
const DRAWING_COLOR: [f64; 4] = [1.0, 0.6, 0.1, 1.0];

/// Encodes the outlines viewers are drawing (entity `drawing`: each open outline as a line
/// strip, each closed one as a loop) at `ns` into `buf` (cleared first).
pub fn encode_drawing(
    ns: u64,
    open: &[Vec<[f64; 2]>],
    closed: &[Vec<[f64; 2]>],
    buf: &mut Vec<u8>,
) {
    let line = |points: &[[f64; 2]], kind| line(points, kind, 0.02, 0.06, DRAWING_COLOR);
    let mut e = entity("drawing");
    e.timestamp = Some(timestamp(ns));
    e.lines = open
        .iter()
        .filter(|o| !o.is_empty())
        .map(|o| line(o, line_primitive::Type::LineStrip))
        .chain(
            closed
                .iter()
                .map(|o| line(o, line_primitive::Type::LineLoop)),
        )
        .collect();
    let update = SceneUpdate {
        deletions: Vec::new(),
        entities: vec![e],
    };
    buf.clear();
    update.encode(buf).expect("a Vec grows to hold any message");
}

/// The cells of a grid of cell size `res` (m) over `arena`: columns and rows.
pub fn grid_cells(arena: &Bounds, res: f64) -> (usize, usize) {
    let nx = ((arena.width() / res).ceil() as usize).max(1);
    let ny = ((arena.height() / res).ceil() as usize).max(1);
    (nx, ny)
}

/// Encodes f over `arena` (cells of `res` m, sampled at their centres, FLOAT32 field `f`,
/// row-major with y outer) at `ns` into `buf` (cleared first).
pub fn encode_grid(ns: u64, f: &ImplicitFunction, arena: &Bounds, res: f64, buf: &mut Vec<u8>) {
    let (nx, ny) = grid_cells(arena, res);
    let values = f.sample_grid(
        arena.min_x + 0.5 * res,
        arena.min_y + 0.5 * res,
        res,
        res,
        nx,
        ny,
    );
    let mut data = Vec::with_capacity(4 * values.len());
    for v in values {
        data.extend_from_slice(&(v as f32).to_le_bytes());
    }
    let grid = Grid {
        timestamp: Some(timestamp(ns)),
        frame_id: FRAME_ID.into(),
        pose: Some(Pose {
            position: Some(Vector3 {
                x: arena.min_x,
                y: arena.min_y,
                z: -0.01,
            }),
            orientation: identity_pose(0.0).and_then(|p| p.orientation),
        }),
        column_count: nx as u32,
        cell_size: Some(Vector2 { x: res, y: res }),
        row_stride: (nx * 4) as u32,
        cell_stride: 4,
        fields: vec![PackedElementField {
            name: "f".into(),
            offset: 0,
            r#type: packed_element_field::NumericType::Float32 as i32,
        }],
        data: Bytes::from(data),
    };
    buf.clear();
    grid.encode(buf).expect("a Vec grows to hold any message");
}

#[cfg(test)]
mod tests {
    use super::*;
    use prost::Message as _;

    #[test]
    fn a_robot_triangle_points_along_its_heading() {
        let mut b = SceneBuilder::new(RobotGlyph::Box {
            length: 0.4,
            width: 0.2,
            height: 0.3,
        });
        let (x, y, th) = ([1.0, 5.0], [2.0, 6.0], [std::f64::consts::FRAC_PI_2, 0.0]);
        let z = [0.0; 2];
        let truth = Truth {
            x: &x,
            y: &y,
            theta: &th,
            vx: &z,
            vy: &z,
            active: &[true, false],
        };
        let mut buf = Vec::new();
        b.encode_robots(1_500_000_000, &truth, &mut buf);
        let u = SceneUpdate::decode(buf.as_slice()).unwrap();
        let e = &u.entities[0];
        assert_eq!(e.id, "robots");
        assert_eq!(e.timestamp.unwrap().sec(), 1);
        let p = &e.triangles[0].points;
        assert_eq!(p.len(), 3, "the inactive robot is not drawn");
        // Heading +y: the tip is 0.2 m above the centre, the rear corners 0.2 m below.
        assert!((p[0].x - 1.0).abs() < 1e-3 && (p[0].y - 2.2).abs() < 1e-3);
        assert!(
            p.iter().all(|v| (v.x * 1024.0).fract() == 0.0),
            "on the drawing grid"
        );
        assert!((p[1].y - 1.8).abs() < 1e-3 && (p[2].y - 1.8).abs() < 1e-3);
        assert!((p[1].x - p[2].x).abs() > 0.19);
    }

    #[test]
    fn a_point_mass_keeps_its_last_direction_when_it_stops() {
        let mut b = SceneBuilder::new(RobotGlyph::Sphere { diameter: 1.0 });
        let (x, y, th) = ([0.0], [0.0], [0.0]);
        let mut buf = Vec::new();
        let moving = Truth {
            x: &x,
            y: &y,
            theta: &th,
            vx: &[0.0],
            vy: &[-1.0],
            active: &[true],
        };
        b.encode_robots(0, &moving, &mut buf);
        let still = Truth {
            vy: &[0.0],
            ..moving
        };
        b.encode_robots(1, &still, &mut buf);
        let u = SceneUpdate::decode(buf.as_slice()).unwrap();
        let tip = u.entities[0].triangles[0].points[0];
        assert!(tip.x.abs() < 1e-3 && (tip.y + 0.5).abs() < 1e-3, "{tip:?}");
    }

    #[test]
    fn the_grid_holds_f_at_cell_centres() {
        use isoswarm_core::implicit::Constraint;
        let c = |x, y, value| Constraint { x, y, value };
        let (f, _) = ImplicitFunction::fit(&[
            c(0.0, 0.0, -1.0),
            c(1.0, 0.0, 0.0),
            c(0.0, 1.0, 0.0),
            c(-1.0, 0.0, 0.0),
            c(0.0, -1.0, 0.0),
        ])
        .unwrap();
        let arena = Bounds {
            min_x: -2.0,
            min_y: -1.0,
            max_x: 2.0,
            max_y: 1.0,
        };
        let mut buf = Vec::new();
        encode_grid(7, &f, &arena, 0.5, &mut buf);
        let g = Grid::decode(buf.as_slice()).unwrap();
        assert_eq!((g.column_count, g.row_stride, g.cell_stride), (8, 32, 4));
        assert_eq!(g.data.len(), 8 * 4 * 4);
        let at = |col: usize, row: usize| {
            let k = 4 * (row * 8 + col);
            f32::from_le_bytes(g.data[k..k + 4].try_into().unwrap()) as f64
        };
        assert!((at(0, 0) - f.value(-1.75, -0.75)).abs() < 1e-5);
        assert!((at(5, 2) - f.value(0.75, 0.25)).abs() < 1e-5);
    }
}
