#include "Modules/Perception/MSERSIFTDetector/MSERSIFTDetector.h"

#include "Framework/ModuleRegistry.h"

namespace cuefusion {

CUEFUSION_MODULE(MSERSIFTDetector, "Perception")

}  // namespace cuefusion
