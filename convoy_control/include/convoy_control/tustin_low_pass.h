// First-order low-pass filter omega_c / (s + omega_c) discretised with the Tustin (bilinear)
// transform, exactly the form of the thesis's Eq 4.7 / 5.15:
//     y(i) = [ y(i-1) (2 - dt wc) + dt wc (u(i) + u(i-1)) ] / (2 + dt wc)
// with wc = 2 pi cutoff_hz (the thesis gives the cutoff in Hz, Table 6.1: 0.2 Hz).
// The initial input and output are zero (Sec 5.2: "The initial value ... set to zero").
#pragma once

namespace convoy_control
{
class TustinLowPass
{
public:
  /// @param cutoff_hz cutoff frequency (> 0), Hz.
  explicit TustinLowPass(double cutoff_hz = 0.2);

  /// Feeds one sample u taken dt_s (> 0) after the previous one; returns the filtered value.
  /// A non-positive or non-finite dt leaves the state unchanged and returns the last output.
  double update(double u, double dt_s);

  double value() const { return y_; }
  void setCutoff(double cutoff_hz) { cutoff_hz_ = cutoff_hz; }
  double cutoff() const { return cutoff_hz_; }
  void reset()
  {
    y_ = 0.0;
    u_prev_ = 0.0;
  }

private:
  double cutoff_hz_;
  double y_ = 0.0;
  double u_prev_ = 0.0;
};

}  // namespace convoy_control
