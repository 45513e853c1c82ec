#include "Modules/Perception/DoGSIFTDetector/DoGSIFTDetector.h"

#include "Framework/ModuleRegistry.h"

namespace cuefusion {

CUEFUSION_MODULE(DoGSIFTDetector, "Perception")

}  // namespace cuefusion
