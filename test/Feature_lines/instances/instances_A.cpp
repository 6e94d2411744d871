// Half of the detect_feature_lines() instances of pipeline_instances.h (see there).
#define FEATURE_LINES_DEFINE_INSTANCES
#include "pipeline_instances.h"

#define FEATURE_LINES_DEFINE_INSTANCE(NP, TM) FEATURE_LINES_INSTANCE(, NP, TM)
FEATURE_LINES_INSTANCES_A(FEATURE_LINES_DEFINE_INSTANCE)
FEATURE_LINES_SHARED_STAGES_A()
