#pragma once
// Equivalent surface speed of the spreading tool's kinematics (DESIGN.md section 4; paper.tex,
// "Computational Results" and the table of equivalent maximal rotational velocities): the peak
// speed of the roller surface is what the study compares across counter-rotation, angular
// oscillation and transverse oscillation. One place for the conversions, shared by the actuator
// model and the kinematics. SI units throughout; rpm is revolutions per minute.

namespace spreadsim::motion {

// Counter-rotation at angular velocity omega: v = omega R.
double rotation_surface_speed(double angular_velocity_rad_s, double radius_m);
// Peak surface speed of theta(t) = theta0 sin(2 pi f t): v = 2 pi f theta0 R.
double angular_oscillation_surface_speed(double frequency_hz, double angular_amplitude_rad,
                                         double radius_m);
// Peak surface speed of u(t) = u0 sin(2 pi f t): v = 2 pi f u0.
double transverse_surface_speed(double frequency_hz, double amplitude_m);

// Transverse amplitude with the same surface displacement as an angular amplitude: the arc
// theta0 R (the study's 1 degree on a 10 mm roller is 0.087 mm).
double arc_length_amplitude(double angular_amplitude_rad, double radius_m);

double rpm_to_surface_speed(double rpm, double radius_m);
double surface_speed_to_rpm(double surface_speed_m_s, double radius_m);

// Frequencies that give a surface speed; the amplitude and radius must be positive.
double transverse_frequency_for_surface_speed(double surface_speed_m_s, double amplitude_m);
double angular_oscillation_frequency_for_surface_speed(double surface_speed_m_s,
                                                       double angular_amplitude_rad,
                                                       double radius_m);

}  // namespace spreadsim::motion
