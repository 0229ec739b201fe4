// superion-security-peer: one participant of the DDS Security tests, with whatever identity the
// environment gives it (SUPERION_DDS_SECURITY, SUPERION_DDS_IDENTITY; none: security off). It
// publishes or subscribes operator commands or camera images and says on stdout what happened:
//   refused: ...   the local access control refused the reader or writer (exit 3)
//   ready          the reader exists (subscribers)
//   matched N      readers matched within the wait (publishers)
//   sent N / received N
// usage: superion-security-peer publish-commands|subscribe-commands|publish-images|subscribe-images
//                               DOMAIN COUNT WAIT_S
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "superion/transport/errors.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/topics.h"
#include "superion/transport/writer.h"

namespace {

using namespace superion;
using Clock = std::chrono::steady_clock;

msg::OperatorCommand make(std::uint64_t i, const msg::OperatorCommand*) {
  msg::OperatorCommand c;
  c.header.frame_id = "console";
  c.command_id = i;
  c.issuer = "security-test";
  c.target_role = "auv";
  c.kind = msg::CommandKind::engage_servo;
  return c;
}

msg::Image make(std::uint64_t i, const msg::Image*) {
  msg::Image m;
  m.header.frame_id = "camera";
  m.header.stamp = {static_cast<std::int32_t>(i), 0};
  m.width = 64;
  m.height = 48;
  m.encoding = "mono8";
  m.step = 64;
  m.data.assign(64 * 48, static_cast<std::uint8_t>(i));
  return m;
}

template <class T>
int publish(transport::Participant& p, const char* topic, const transport::Qos& qos, int count, int wait_s) {
  std::unique_ptr<transport::Writer<T>> writer;
  try {
    writer = std::make_unique<transport::Writer<T>>(p, topic, qos);
  } catch (const transport::DdsError& e) {
    std::cout << "refused: " << e.what() << std::endl;
    return 3;
  }
  writer->wait_for_readers(1, std::chrono::seconds(wait_s));
  std::cout << "matched " << writer->matched_readers() << std::endl;
  int sent = 0;
  for (int i = 1; i <= count; ++i) {
    if (writer->write(make(static_cast<std::uint64_t>(i), static_cast<const T*>(nullptr)))) ++sent;
  }
  std::cout << "sent " << sent << std::endl;
  writer->wait_for_acks(std::chrono::seconds(5));
  return 0;
}

template <class T>
int subscribe(transport::Participant& p, const char* topic, const transport::Qos& qos, int count, int wait_s) {
  std::unique_ptr<transport::Reader<T>> reader;
  try {
    reader = std::make_unique<transport::Reader<T>>(p, topic, qos);
  } catch (const transport::DdsError& e) {
    std::cout << "refused: " << e.what() << std::endl;
    return 3;
  }
  std::cout << "ready" << std::endl;
  std::vector<transport::Sample<T>> samples;
  const auto deadline = Clock::now() + std::chrono::seconds(wait_s);
  while (samples.size() < static_cast<std::size_t>(count) && Clock::now() < deadline) {
    if (reader->wait(std::chrono::milliseconds(200))) reader->take(samples, 256);
  }
  std::cout << "received " << samples.size() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: superion-security-peer ACTION DOMAIN COUNT WAIT_S\n";
    return 2;
  }
  const std::string action = argv[1];
  const int domain = std::atoi(argv[2]);
  const int count = std::atoi(argv[3]);
  const int wait_s = std::atoi(argv[4]);
  try {
    transport::Participant p(domain, "superion-security-peer");
    namespace topics = transport::topics;
    const auto images = transport::Qos::reliable_stream(64);
    if (action == "publish-commands") return publish<msg::OperatorCommand>(p, topics::kOperatorCommand, transport::Qos::command(), count, wait_s);
    if (action == "subscribe-commands") return subscribe<msg::OperatorCommand>(p, topics::kOperatorCommand, transport::Qos::command(), count, wait_s);
    if (action == "publish-images") return publish<msg::Image>(p, topics::kAuvImage, images, count, wait_s);
    if (action == "subscribe-images") return subscribe<msg::Image>(p, topics::kAuvImage, images, count, wait_s);
    std::cerr << "unknown action " << action << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << std::endl;
    return 1;
  }
}
