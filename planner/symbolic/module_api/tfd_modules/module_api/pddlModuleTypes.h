// Compatibility path: TFD/M modules include "tfd_modules/module_api/pddlModuleTypes.h". With
// -I <attache>/planner/symbolic/module_api they get Attaché's source-compatible API.
#include "../../tfdm_interface.h"
