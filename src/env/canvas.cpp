#include "env/canvas.hpp"

#include <cairo.h>

#include <cstddef>

#include "core/error.hpp"

namespace pidail {

namespace {

void set(cairo_t* cr, Rgb c) {
    cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void path(cairo_t* cr, const double* xy, int n) {
    cairo_new_path(cr);
    cairo_move_to(cr, xy[0], xy[1]);
    for (ptrdiff_t i = 1; i < n; ++i) cairo_line_to(cr, xy[2 * i], xy[2 * i + 1]);
    cairo_close_path(cr);
}

}  // namespace

struct Canvas::Impl {
    cairo_surface_t* surface = nullptr;
    cairo_t* cr = nullptr;
    int32_t width = 0;
    int32_t height = 0;
    double unit = 1.0;  // pixels per world unit, for line widths
};

Canvas::Canvas(int32_t width, int32_t height, double view_w, double view_h) : impl_(std::make_unique<Impl>()) {
    if (width < 1 || width > kMaxCanvasSide || height < 1 || height > kMaxCanvasSide) {
        fail(ErrorKind::invalid_argument, "width x height is ", width, " x ", height, "; each must be 1 .. ",
             kMaxCanvasSide);
    }
    impl_->width = width;
    impl_->height = height;
    impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
    if (cairo_surface_status(impl_->surface) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(impl_->surface);
        fail(ErrorKind::out_of_memory, "Cairo could not make a ", width, " x ", height, " image");
    }
    impl_->cr = cairo_create(impl_->surface);
    // World units, y up: flip, then scale the view onto the pixels.
    cairo_translate(impl_->cr, 0.0, height);
    cairo_scale(impl_->cr, width / view_w, -height / view_h);
    impl_->unit = width / view_w;
}

Canvas::~Canvas() {
    cairo_destroy(impl_->cr);
    cairo_surface_destroy(impl_->surface);
}

void Canvas::clear(Rgb colour) {
    set(impl_->cr, colour);
    cairo_paint(impl_->cr);
}

void Canvas::polygon(const double* xy, int n, Rgb fill) {
    path(impl_->cr, xy, n);
    set(impl_->cr, fill);
    cairo_fill(impl_->cr);
}

void Canvas::polygon_outline(const double* xy, int n, Rgb colour, double line_width) {
    path(impl_->cr, xy, n);
    set(impl_->cr, colour);
    cairo_set_line_width(impl_->cr, line_width);
    cairo_stroke(impl_->cr);
}

void Canvas::circle(double x, double y, double radius, Rgb fill) {
    cairo_new_path(impl_->cr);
    cairo_arc(impl_->cr, x, y, radius, 0.0, 2.0 * 3.141592653589793);
    set(impl_->cr, fill);
    cairo_fill(impl_->cr);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb colour, double line_width) {
    cairo_new_path(impl_->cr);
    cairo_move_to(impl_->cr, x0, y0);
    cairo_line_to(impl_->cr, x1, y1);
    set(impl_->cr, colour);
    cairo_set_line_width(impl_->cr, line_width);
    cairo_stroke(impl_->cr);
}

void Canvas::read_rgb(uint8_t* out) const {
    cairo_surface_flush(impl_->surface);
    const unsigned char* data = cairo_image_surface_get_data(impl_->surface);
    const int stride = cairo_image_surface_get_stride(impl_->surface);
    for (int32_t y = 0; y < impl_->height; ++y) {
        // RGB24 keeps each pixel as a native-endian 32-bit xRGB word.
        const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride);
        for (int32_t x = 0; x < impl_->width; ++x) {
            const uint32_t p = row[x];
            *out++ = static_cast<uint8_t>(p >> 16);
            *out++ = static_cast<uint8_t>(p >> 8);
            *out++ = static_cast<uint8_t>(p);
        }
    }
}

}  // namespace pidail
