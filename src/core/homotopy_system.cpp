#include "homotopath/homotopy_system.hpp"

namespace homotopath {

template <class T>
HomotopySystem<T>::HomotopySystem(const ObstacleField<T>& field, Vec2<T> start, Vec2<T> goal, T m1,
                                  T m2)
    : field_(&field), start_(start), goal_(goal), m1_(m1), m2_(m2) {
  const T a = goal.x, b = goal.y;
  q_ = field.evaluate(a, b).w;
  const auto line = [&](T m, T x, T y) { return -y - m * x + (b + m * a); };
  f1a_ = line(m1, start.x, start.y);
  f2a_ = line(m2, start.x, start.y) + field.evaluate(start.x, start.y).w - q_;
  c1_ = start.y + m1 * start.x;
  lambda_den_ = b + m1 * (a - start.x) - start.y;
}

template <class T>
HomotopyValue<T> HomotopySystem<T>::evaluate(const Point3<T>& p) const {
  const T a = goal_.x, b = goal_.y;
  const FieldValue<T> field_value = field_->evaluate(p.x, p.y);
  const T s = T(1) - p.lambda;
  HomotopyValue<T> value;
  value.h1 = -p.y - m1_ * p.x + (b + m1_ * a) - s * f1a_;
  value.h2 = -p.y - m2_ * p.x + (b + m2_ * a) + field_value.w - q_ - s * f2a_;
  value.dh1 = {-m1_, T(-1), f1a_};
  value.dh2 = {-m2_ + field_value.dw_dx, T(-1) + field_value.dw_dy, f2a_};
  return value;
}

template class HomotopySystem<float>;
template class HomotopySystem<double>;

}  // namespace homotopath
