#ifndef pbx_microstructure_power_diagram_h
#define pbx_microstructure_power_diagram_h

#include <array>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Cells of the power (Laguerre) diagram of circles on the periodic
     * rectangle [0, P_x) x [0, P_y) (m): cell i holds the points x with
     * |x - c_i|^2 - r_i^2 <= |x - c_j|^2 - r_j^2 for every j (and every
     * periodic image of j). For circles that do not overlap each circle lies
     * inside its own cell, and cell areas follow circle areas.
     *
     * Returns, per circle, the vertices of its cell (m, counter-clockwise,
     * not wrapped: the cell lies around c_i even where it crosses a period).
     * Neighbours are found with a Boost.Geometry R-tree.
     */
    std::vector<std::vector<std::array<double, 2>>>
    power_diagram_cells(const std::vector<std::array<double, 2>> &centres,
                        const std::vector<double>                &radii,
                        const double                              period_x,
                        const double                              period_y);
  } // namespace Microstructure
} // namespace pbx

#endif
