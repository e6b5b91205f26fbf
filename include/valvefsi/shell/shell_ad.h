#ifndef valvefsi_shell_shell_ad_h
#define valvefsi_shell_shell_ad_h

#include <Sacado.hpp>

namespace valvefsi
{
  namespace shell
  {
    /// First and (nested) second derivatives with respect to the 15 local
    /// geometry numbers of a point (KirchhoffLove ReferencePoint::q).
    using ADFirst  = Sacado::Fad::SFad<double, 15>;
    using ADSecond = Sacado::Fad::SFad<ADFirst, 15>;
  } // namespace shell
} // namespace valvefsi

#endif
