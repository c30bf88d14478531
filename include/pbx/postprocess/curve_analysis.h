#ifndef pbx_postprocess_curve_analysis_h
#define pbx_postprocess_curve_analysis_h

#include <vector>

namespace pbx
{
  namespace Postprocess
  {
    /** One row of the stress-strain history (s, 1, Pa; compression
     * positive). */
    struct HistoryPoint
    {
      double time, strain, stress;
    };

    /** The peak of a stress-strain curve and its pre-peak slope. */
    struct CurveFigures
    {
      /** The row of largest stress (all zero for an empty curve). */
      HistoryPoint peak = {0, 0, 0};
      /** Least-squares slope of stress against strain over the rows up to
       * the peak whose stress lies between 20 % and 80 % of the peak (Pa);
       * NaN with fewer than two such rows. */
      double prepeak_slope = 0;
    };

    /** The peak and the pre-peak slope of @p curve. */
    CurveFigures
    analyse_curve(const std::vector<HistoryPoint> &curve);
  } // namespace Postprocess
} // namespace pbx

#endif
