// Pictures of the legged robots. The planar robots are seen from the side
// (MuJoCo's tracking camera looks along +y), the view following the torso;
// Ant is seen obliquely from its front left and above. Both projections are
// orthographic, which maps a capsule onto a flat capsule of the same radius
// and a sphere onto a circle, so every shape is drawn exactly; shapes are
// painted far to near.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

#include "env/canvas.hpp"
#include "env/legged/legged_env.hpp"

namespace pidail::legged {

namespace {

constexpr Rgb kSky = {222, 232, 242};
constexpr Rgb kFloor = {204, 217, 204};
constexpr Rgb kFloorLine = {150, 165, 150};
constexpr Rgb kOutline = {60, 45, 30};
constexpr Rgb kBody = {204, 153, 102};
constexpr Rgb kSecondLimb = {178, 77, 153};  // Walker2d's left leg, as MuJoCo's model colours it

struct Shape {
    double depth;           // larger is farther from the viewer
    double x0, y0, x1, y1;  // view coordinates of the capsule's ends (equal for a sphere)
    double radius;
    Rgb colour;
};

// An orthographic camera: world point -> (view x, view y, depth).
struct Camera {
    Vec3 right, up, forward, target;
    double half_width = 1.0;  // metres from the view's centre to its side

    Vec3 project(const Vec3& p) const {
        const Vec3 d = p - target;
        return {d.dot(right), d.dot(up), d.dot(forward)};
    }
};

void paint(Canvas& canvas, std::vector<Shape>& shapes, double scale, double cx, double cy) {
    std::sort(shapes.begin(), shapes.end(), [](const Shape& a, const Shape& b) { return a.depth > b.depth; });
    for (const Shape& s : shapes) {
        const double x0 = cx + s.x0 * scale;
        const double y0 = cy + s.y0 * scale;
        const double x1 = cx + s.x1 * scale;
        const double y1 = cy + s.y1 * scale;
        const double r = s.radius * scale;
        const double outline = std::max(1.0, 0.12 * r);
        for (int pass = 0; pass < 2; ++pass) {
            const Rgb colour = pass == 0 ? kOutline : s.colour;
            const double radius = pass == 0 ? r + outline : r;
            canvas.circle(x0, y0, radius, colour);
            canvas.circle(x1, y1, radius, colour);
            if (x0 != x1 || y0 != y1) canvas.line(x0, y0, x1, y1, colour, 2 * radius);
        }
    }
}

}  // namespace

void LeggedEnv::draw(uint8_t* rgb, int32_t width, int32_t height) const {
    const std::vector<BodyMotion> bodies = robot_.bodies();
    const RobotSpec& spec = robot_.spec();
    const Vec3 torso = bodies[0].origin;
    Camera cam;
    const bool planar = spec.root == RootKind::planar;
    if (planar) {
        cam.right = Vec3::UnitX();
        cam.up = Vec3::UnitZ();
        cam.forward = Vec3::UnitY();  // looking along +y, as the tracking camera does
        cam.target = Vec3(torso.x(), 0.0, task_ == Task::half_cheetah ? 0.45 : 0.75);
        cam.half_width = task_ == Task::half_cheetah ? 1.6 : 1.9;
    } else {
        const double azimuth = M_PI / 4;  // from the front left
        const double elevation = 0.6;     // radians above the horizon
        const Vec3 towards(-std::cos(elevation) * std::cos(azimuth), -std::cos(elevation) * std::sin(azimuth),
                           -std::sin(elevation));
        cam.forward = towards.normalized();
        cam.right = cam.forward.cross(Vec3::UnitZ()).normalized();
        cam.up = cam.right.cross(cam.forward);
        cam.target = Vec3(torso.x(), torso.y(), 0.3);
        cam.half_width = 2.2;
    }
    const double view_w = 600.0;
    const double view_h = view_w * height / width;
    const double scale = view_w / (2 * cam.half_width);
    Canvas canvas(width, height, view_w, view_h);
    canvas.clear(kSky);
    const double cx = view_w / 2;
    const double cy = view_h / 2;

    // The floor: a band below the ground line from the side, a grid of
    // metre lines from above, both moving with the world so motion shows.
    if (planar) {
        const double ground = cy + cam.project(Vec3::Zero()).y() * scale;
        const double band[] = {0, 0, view_w, 0, view_w, ground, 0, ground};
        canvas.polygon(band, 4, kFloor);
        canvas.line(0, ground, view_w, ground, kFloorLine, 2.0);
        // Ticks every half metre, counted rather than summed: far from the
        // origin x + 0.5 == x in floating point.
        const double step = 0.5;
        const double first = std::floor((torso.x() - cam.half_width) / step) * step;
        const int ticks = static_cast<int>(2 * cam.half_width / step) + 2;
        for (int k = 0; k < ticks; ++k) {
            const double px = cx + (first + k * step - cam.target.x()) * scale;
            canvas.line(px, ground, px, ground - 0.08 * scale, kFloorLine, 1.5);
        }
    } else {
        const double reach = 4.0;
        const double x0 = std::floor(torso.x()) - reach;
        const double y0 = std::floor(torso.y()) - reach;
        double corners[8];
        const Vec3 quad[4] = {
            {x0, y0, 0}, {x0 + 2 * reach, y0, 0}, {x0 + 2 * reach, y0 + 2 * reach, 0}, {x0, y0 + 2 * reach, 0}};
        for (size_t i = 0; i < 4; ++i) {
            const Vec3 p = cam.project(quad[i]);
            corners[2 * i] = cx + p.x() * scale;
            corners[2 * i + 1] = cy + p.y() * scale;
        }
        canvas.polygon(corners, 4, kFloor);
        for (int i = 0; i <= 2 * static_cast<int>(reach); ++i) {
            const Vec3 a = cam.project({x0 + i, y0, 0});
            const Vec3 b = cam.project({x0 + i, y0 + 2 * reach, 0});
            const Vec3 c = cam.project({x0, y0 + i, 0});
            const Vec3 d = cam.project({x0 + 2 * reach, y0 + i, 0});
            canvas.line(cx + a.x() * scale, cy + a.y() * scale, cx + b.x() * scale, cy + b.y() * scale, kFloorLine, 1);
            canvas.line(cx + c.x() * scale, cy + c.y() * scale, cx + d.x() * scale, cy + d.y() * scale, kFloorLine, 1);
        }
    }

    std::vector<Shape> shapes;
    for (size_t b = 0; b < bodies.size(); ++b) {
        const BodyMotion& m = bodies[b];
        const bool second_limb = task_ == Task::walker2d && spec.bodies[b].name.find("_left") != std::string::npos;
        for (const GeomSpec& g : spec.bodies[b].geoms) {
            const Vec3 p0 = cam.project(m.origin + m.rotation * g.from);
            const Vec3 p1 = g.shape == GeomSpec::Shape::sphere ? p0 : cam.project(m.origin + m.rotation * g.to);
            // From the side, the near leg is painted last; Walker2d's left
            // leg stands behind the right one.
            const double depth = planar ? (second_limb ? 1.0 : 0.0) : 0.5 * (p0.z() + p1.z());
            shapes.push_back({depth, p0.x(), p0.y(), p1.x(), p1.y(), g.radius, second_limb ? kSecondLimb : kBody});
        }
    }
    paint(canvas, shapes, scale, cx, cy);
    canvas.read_rgb(rgb);
}

}  // namespace pidail::legged
