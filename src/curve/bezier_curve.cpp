#include "swept/curve/bezier_curve.h"

namespace swept {

std::vector<Point2> controlHull(const BezierCurve<Point2>& c) { return convexHull(c.cp); }

bool controlHullContains(const BezierCurve<Point2>& c, const Point2& q, double tol) {
    return convexHullContains(controlHull(c), q, tol);
}

}  // namespace swept
