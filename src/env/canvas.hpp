// A small drawing surface over Cairo for rendering environments: shapes in
// the environment's own units with y pointing up (as physics has it), read
// back as packed RGB24 bytes (3 per pixel, rows top to bottom, no padding).
#pragma once

#include <cstdint>
#include <memory>

namespace pidail {

// The largest width or height a canvas (and so a rendering) may have.
constexpr int32_t kMaxCanvasSide = 8192;

struct Rgb {
    double r = 0, g = 0, b = 0;  // 0 .. 255
};

class Canvas {
public:
    // width x height pixels showing the rectangle [0, view_w] x [0, view_h]
    // of the world; Error(invalid_argument) for a size outside 1 .. 8192.
    Canvas(int32_t width, int32_t height, double view_w, double view_h);
    ~Canvas();
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    void clear(Rgb colour);
    // A closed polygon of n points (xy pairs), filled, with an optional outline.
    void polygon(const double* xy, int n, Rgb fill);
    void polygon_outline(const double* xy, int n, Rgb colour, double line_width);
    void circle(double x, double y, double radius, Rgb fill);
    void line(double x0, double y0, double x1, double y1, Rgb colour, double line_width);

    // width * height * 3 bytes.
    void read_rgb(uint8_t* out) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pidail
