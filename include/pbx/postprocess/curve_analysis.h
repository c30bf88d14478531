#ifndef pbx_postprocess_curve_analysis_h
#define pbx_postprocess_curve_analysis_h

#include <pbx/solver/history_point.h>

#include <vector>

namespace pbx
{
  namespace Postprocess
  {
    using HistoryPoint = Solver::HistoryPoint;

    /** The peak of a stress-strain curve and its pre-peak slope; of a
     * curve that ends in tension (nominal strain below 0), the peak of
     * tension (the most negative stress). */
    struct CurveFigures
    {
      /** The row of largest stress, in tension of most negative stress (all
       * zero for an empty curve or one that never leaves zero). */
      HistoryPoint peak;
      /** Least-squares slope of stress against strain over the rows up to
       * the peak whose stress lies between 20 % and 80 % of the peak (Pa;
       * positive in tension too); NaN with fewer than two such rows. */
      double prepeak_slope = 0;
      /** Whether the stress falls after the peak, by at least 2 % of it,
       * before the curve ends: else the peak is only the last rise. */
      bool peak_inside = false;
    };

    /** The peak and the pre-peak slope of @p curve. */
    CurveFigures
    analyse_curve(const std::vector<HistoryPoint> &curve);
  } // namespace Postprocess
} // namespace pbx

#endif
