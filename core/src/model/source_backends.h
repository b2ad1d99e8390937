#pragma once
// Entry points of the source kinds that live in other core modules; openSource() dispatches to them.
#include <memory>
#include <string>

#include "lidarbench/frame_source.h"

namespace lb::detail {

std::unique_ptr<FrameSource> openPcapSource(const std::string& path,
                                            const SourceOptions& options);  // velodyne/
std::unique_ptr<FrameSource> openUdpSource(const std::string& spec,
                                           const SourceOptions& options);  // velodyne/
std::unique_ptr<FrameSource> openSimSource(const std::string& spec, const SourceOptions& options);   // sim/
std::unique_ptr<FrameSource> openFileSource(const std::string& path, const SourceOptions& options);  // model/

}  // namespace lb::detail

namespace lb::detail {
std::unique_ptr<FrameSource> openBagSource(const std::string& spec, const SourceOptions& options);  // bag/
}  // namespace lb::detail
