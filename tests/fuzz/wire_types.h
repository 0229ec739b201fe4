#pragma once
// The wire types the CDR fuzz targets decode: the list of engine/transport's explicit
// instantiations of from_cdr/to_cdr (SUPERION_FOR_EACH_WIRE_TYPE in engine/transport/src/wire.h).
#include <cstddef>
#include <tuple>

#include "superion/transport/messages.h"

namespace superion::fuzz {

using WireTypes = std::tuple<msg::Image, msg::CompressedImage, msg::PointCloud2, msg::Range, msg::PoseStamped,
                             msg::TwistStamped, msg::TrackState, msg::IbvsState, msg::RecognitionState,
                             msg::OperatorCommand, msg::CommandAck, msg::VehicleNavigation, msg::Heartbeat,
                             msg::BodyVelocityReq>;
inline constexpr std::size_t kWireTypeCount = std::tuple_size_v<WireTypes>;

// Calls f.template operator()<T>() for the index-th wire type.
template <class F, std::size_t I = 0>
void with_wire_type(std::size_t index, F&& f) {
  if constexpr (I < kWireTypeCount) {
    if (index == I) {
      f.template operator()<std::tuple_element_t<I, WireTypes>>();
    } else {
      with_wire_type<F, I + 1>(index, static_cast<F&&>(f));
    }
  }
}

}  // namespace superion::fuzz
