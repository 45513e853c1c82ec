#include "Tests/Framework/ToyModules.h"

#include "Framework/ModuleRegistry.h"

namespace cuefusion {
CUEFUSION_MODULE(ZetaProducer, "Test")
CUEFUSION_MODULE(AlphaConsumer, "Test")
CUEFUSION_MODULE(CounterProducer, "Test")
CUEFUSION_MODULE(EchoReader, "Test")
CUEFUSION_MODULE(Incrementer, "Test")
CUEFUSION_MODULE(OtherProducer, "Test")
CUEFUSION_MODULE(CycleFirst, "Test")
CUEFUSION_MODULE(CycleSecond, "Test")
CUEFUSION_MODULE(OrphanConsumer, "Test")
}  // namespace cuefusion
