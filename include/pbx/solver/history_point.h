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
     * the waves); and the lateral stress, the area average of -P_xx.
     */
    struct HistoryPoint
    {
      double time            = 0;
      double strain          = 0;
      double stress          = 0;
      double top_reaction    = 0;
      double bottom_reaction = 0;
      double lateral_stress  = 0;
    };
  } // namespace Solver
} // namespace pbx

#endif
