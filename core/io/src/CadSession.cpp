// Open CASCADE's process-wide session settings that an import or an export changes for its
// own transfer (see CadFaces.h).
#include "CadFaces.h"

#include <Interface_Static.hxx>
#include <STEPControl_Controller.hxx>

namespace io::detail {

SessionUnitGuard::SessionUnitGuard() {
    STEPControl_Controller::Init(); // defines xstep.cascade.unit (for IGES transfers too)
    m_before = Interface_Static::CVal("xstep.cascade.unit");
}

SessionUnitGuard::~SessionUnitGuard() {
    if (!m_before.empty())
        Interface_Static::SetCVal("xstep.cascade.unit", m_before.c_str());
}

} // namespace io::detail
