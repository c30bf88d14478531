#ifndef pbx_cohesive_face_frame_h
#define pbx_cohesive_face_frame_h

#include <cmath>

namespace pbx
{
  namespace Cohesive
  {
    /**
     * The current frame of a face with two node pairs, shared by the
     * cohesive loop and by contact on failed faces.
     *
     * A face has eight degrees of freedom d[0..7]: (ux, uy) of node pair a
     * on the minus side (a-), then its plus side (a+), then b-, b+. Its
     * reference tangent is T = X_b - X_a. The current mid-surface tangent is
     * @f[ \boldsymbol\tau = \mathbf T + \tfrac12\left(u_{b^-} + u_{b^+}
     *     - u_{a^-} - u_{a^+}\right), \qquad
     *     \mathbf t = \boldsymbol\tau/|\boldsymbol\tau|, \qquad
     *     \mathbf n = (-t_y, t_x), @f]
     * with n from the minus to the plus side. At node pair p the separation
     * is @f$\Delta = u_{p^+} - u_{p^-}@f$ with @f$\Delta_n = \Delta\cdot n@f$
     * (positive: open) and @f$\Delta_t = \Delta\cdot t@f$.
     *
     * <h3>Forces consistent with the rotating frame</h3>
     * A law with tractions (T_n, T_t) per unit area at the two pairs, weight
     * w (half the reference length) each, does the virtual work
     * @f$ w \sum_p (T_n\,\delta\Delta_n + T_t\,\delta\Delta_t)@f$. Since n and
     * t turn with the face,
     * @f[ \delta\Delta_n = \delta\Delta\cdot n - \Delta_t\,
     *     \frac{n\cdot\delta\boldsymbol\tau}{|\boldsymbol\tau|},\qquad
     *     \delta\Delta_t = \delta\Delta\cdot t + \Delta_n\,
     *     \frac{n\cdot\delta\boldsymbol\tau}{|\boldsymbol\tau|}, @f]
     * so besides the pair forces @f$\mp w(T_n n + T_t t)@f$ on the plus and
     * minus nodes the face carries the moment
     * @f[ \mathbf G = \frac{n}{|\boldsymbol\tau|}\sum_p w\,(T_t\Delta_n -
     *     T_n\Delta_t), \qquad f_{a^\pm} \mathrel{+}= \tfrac12\mathbf G,\quad
     *     f_{b^\pm} \mathrel{-}= \tfrac12\mathbf G . @f]
     * Without it the forces are not the gradient of the face's energy
     * whenever the law is not isotropic in (Delta_n, Delta_t): a damaged
     * face in compression (T_n = K0 Delta_n, T_t softened), or a failed face
     * in contact. In a 3 mm specimen at 50 m/s the missing moment made
     * 0.22 J/m out of nothing by 3.8 us (doc/contact.md).
     */
    struct FaceFrame
    {
      double tx, ty;     //!< unit tangent t
      double nx, ny;     //!< unit normal n = (-t_y, t_x)
      double inv_length; //!< 1 / |tau| (1/m)

      /** The frame at displacement @p u (local vector indices in @p d). */
      inline FaceFrame(const double       *u,
                       const unsigned int *d,
                       const double       *reference_tangent)
        : FaceFrame(reference_tangent[0],
                    reference_tangent[1],
                    u[d[0]],
                    u[d[1]],
                    u[d[2]],
                    u[d[3]],
                    u[d[4]],
                    u[d[5]],
                    u[d[6]],
                    u[d[7]])
      {}

      /** The same from the reference tangent (@p Tx, @p Ty) and the eight
       * displacements (a-, a+, b-, b+; x then y) as values, for loops that
       * run in SIMD lanes. */
      inline FaceFrame(const double Tx,
                       const double Ty,
                       const double u0,
                       const double u1,
                       const double u2,
                       const double u3,
                       const double u4,
                       const double u5,
                       const double u6,
                       const double u7)
      {
        tx         = Tx + 0.5 * (u4 + u6 - u0 - u2);
        ty         = Ty + 0.5 * (u5 + u7 - u1 - u3);
        inv_length = 1. / std::sqrt(tx * tx + ty * ty);
        tx *= inv_length;
        ty *= inv_length;
        nx = -ty;
        ny = tx;
      }

      /**
       * Whether the two sides of the face have turned by more than a right
       * angle against each other: the current edges of the minus side,
       * x_{b-} - x_{a-}, and of the plus side, x_{b+} - x_{a+}, point into
       * opposite half-planes. In practice only a face with a failed pair
       * gets there (the other pair is the hinge); its mid-surface tau, the
       * mean of the two edges, then shrinks towards zero as they fold back
       * over each other.
       */
      static inline bool
      sides_turned_over(const double       *u,
                        const unsigned int *d,
                        const double       *reference_tangent)
      {
        return sides_turned_over(reference_tangent[0],
                                 reference_tangent[1],
                                 u[d[0]],
                                 u[d[1]],
                                 u[d[2]],
                                 u[d[3]],
                                 u[d[4]],
                                 u[d[5]],
                                 u[d[6]],
                                 u[d[7]]);
      }

      /** The same from values (the arguments of the constructor above). */
      static inline bool
      sides_turned_over(const double Tx,
                        const double Ty,
                        const double u0,
                        const double u1,
                        const double u2,
                        const double u3,
                        const double u4,
                        const double u5,
                        const double u6,
                        const double u7)
      {
        const double mx = Tx + u4 - u0;
        const double my = Ty + u5 - u1;
        const double px = Tx + u6 - u2;
        const double py = Ty + u7 - u3;
        return mx * px + my * py < 0;
      }

      /** Normal and tangential separation of node pair @p pair (0 a, 1 b). */
      inline void
      separation(const double       *u,
                 const unsigned int *d,
                 const unsigned int  pair,
                 double             &dn,
                 double             &dt) const
      {
        const unsigned int *e  = d + 4 * pair;
        const double        jx = u[e[2]] - u[e[0]];
        const double        jy = u[e[3]] - u[e[1]];
        dn                     = jx * nx + jy * ny; // [u].n
        dt                     = jx * tx + jy * ty; // [u].t
      }

      /**
       * Add the forces of tractions (@p tn, @p tt) (Pa) at node pair
       * @p pair with separation (@p dn, @p dt) and weight @p w (m) to
       * @p f, and return the pair's share of the moment,
       * w (T_t Delta_n - T_n Delta_t) (N, per unit thickness times m).
       */
      inline double
      add_pair_force(double             *f,
                     const unsigned int *d,
                     const unsigned int  pair,
                     const double        w,
                     const double        tn,
                     const double        tt,
                     const double        dn,
                     const double        dt) const
      {
        const unsigned int *e  = d + 4 * pair;
        const double        fx = w * (tn * nx + tt * tx);
        const double        fy = w * (tn * ny + tt * ty);
        f[e[0]] += fx; // minus node: +w (T_n n + T_t t)
        f[e[1]] += fy;
        f[e[2]] -= fx; // plus node: the opposite
        f[e[3]] -= fy;
        return w * (tt * dn - tn * dt);
      }

      /** Add the moment G of the summed pair shares @p moment to @p f. */
      inline void
      add_moment(double *f, const unsigned int *d, const double moment) const
      {
        const double gx = 0.5 * moment * inv_length * nx;
        const double gy = 0.5 * moment * inv_length * ny;
        f[d[0]] += gx; // a-, a+: +G/2
        f[d[1]] += gy;
        f[d[2]] += gx;
        f[d[3]] += gy;
        f[d[4]] -= gx; // b-, b+: -G/2
        f[d[5]] -= gy;
        f[d[6]] -= gx;
        f[d[7]] -= gy;
      }
    };
  } // namespace Cohesive
} // namespace pbx

#endif
