#include "drivers/dds/qos.hpp"

namespace ravon::drivers::dds {

QosPtr make_qos(QosProfile profile) {
  QosPtr qos(dds_create_qos());
  const dds_duration_t max_blocking = std::chrono::nanoseconds(kMaxBlockingTime).count();
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, max_blocking);
  switch (profile) {
    case QosProfile::kStream:
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, kStreamHistoryDepth);
      dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
      break;
    case QosProfile::kStatus:
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, kStatusHistoryDepth);
      dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case QosProfile::kMap:
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, kMapHistoryDepth);
      dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
  }
  return qos;
}

}  // namespace ravon::drivers::dds
