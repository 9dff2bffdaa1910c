// Exact volume of a sphere inside the columns of a 2D grid, for the sphere
// mode's grid porosity (docs/model.md#the-sphere-mode): each sphere's
// volume is split among the gas cells, dx dy D, by the part of the sphere
// over each cell's rectangle.
//
// With the sphere of radius R centred at the origin:
//  - left of x = a, a cap of height h = R + a:  V = pi h^2 (3 R - h) / 3;
//  - in the quadrant {x < a, y < b}, the integral over x of the slice discs'
//    areas below y = b (radius rho = sqrt(R^2 - x^2), disc_overlap.hpp):
//    in closed form where a slice lies wholly below (pi rho^2) or above (0)
//    the line, |x| > c = sqrt(R^2 - b^2); for |x| < c by Gauss-Legendre
//    quadrature in theta, x = c sin(theta), where the integrand is smooth
//    (20 points: within 1e-13 of the sphere's volume).
#pragma once

#include "solver/coupling/disc_overlap.hpp"

namespace bubblebed {

// Volume of the sphere (radius r, centre origin) with x < a, m^3.
double sphere_volume_left_of(double r, double a);
// Volume of the sphere (radius r, centre origin) with x < a and y < b, m^3.
double sphere_volume_quadrant(double r, double a, double b);
// A sphere's shares of up to 2 x 2 columns of a 2D binning (columns at
// least a diameter wide), as fractions of its volume; as disc_shares.
DiscShares sphere_shares(double r, double cx, double cy, const BinAxis& ax, const BinAxis& ay);

}  // namespace bubblebed
