// radreg's public API in one header: the estimators and their results (radreg::engine), the
// local trackers and the association front end (radreg::association), and the pipeline from
// radar reports to estimates with its CSV format (radreg::pipeline). It needs only Eigen and
// Boost headers; link the component whose symbols you use (radreg::engine for the estimators
// alone, radreg::pipeline for the pipeline).
#pragma once

#include "radreg/association/front_end.hpp"
#include "radreg/association/local_track.hpp"
#include "radreg/association/tracker.hpp"
#include "radreg/engine/askf_estimator.hpp"
#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/bounds.hpp"
#include "radreg/engine/compensation.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/estimator.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/motion.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/engine/solver.hpp"
#include "radreg/engine/statistics.hpp"
#include "radreg/engine/types.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/geodesy.hpp"
#include "radreg/pipeline/pipeline.hpp"
#include "radreg/pipeline/reports_csv.hpp"
#include "radreg/pipeline/state_io.hpp"
