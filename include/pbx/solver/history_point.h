#ifndef pbx_solver_history_point_h
#define pbx_solver_history_point_h

namespace pbx
{
  namespace Solver
  {
    /**
     * One row of the stress-strain history (s, 1, Pa; compression
     * positive): the nominal strain -u_top/L; the stress of the specimen,
     * the area average of the nominal stress -P_yy; the top and bottom
     * reactions over L (the impactor's and the anvil's forces, which follow
     * the waves); the lateral stress, the area average of -P_xx; and the
     * change of the cells' summed area over L^2, sum_c A_c (det F - 1) / L^2
     * (negative when compressed). In a confined specimen the area between
     * the anvil and the impactor changes by -strain L^2, so
     * cell_area_change + strain is the area the cells share over L^2, less
     * the open cracks: overlap().
     */
    struct HistoryPoint
    {
      double time            = 0;
      double strain          = 0;
      double stress          = 0;
      double top_reaction    = 0;
      double bottom_reaction = 0;
      double lateral_stress  = 0;
      double area_change     = 0;

      /** The net area the cells share, over L^2 (confined specimens: the
       * intact faces' compression under K0, and failed material passing
       * through failed material, less the open cracks). */
      double
      overlap() const
      {
        return area_change + strain;
      }
    };
  } // namespace Solver
} // namespace pbx

#endif
