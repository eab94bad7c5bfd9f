#include "mqtt/mqtt_link.hpp"

#include <boost/asio/post.hpp>
#include <mosquitto.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <utility>

namespace armd::mqtt {

namespace {

using namespace std::chrono_literals;

constexpr auto kFirstRetry = 250ms;
constexpr auto kLastRetry = 2s;
// How long the goodbye (the owner's last messages, then DISCONNECT) may take to go out.
constexpr auto kGoodbye = 1s;
// Messages sent before their PUBACK: the outbox's window (outbox_publisher.hpp) stays within it.
constexpr unsigned kInflight = 32;

void init_library() {
    static std::once_flag once;
    std::call_once(once, [] { mosquitto_lib_init(); });
}

// For MOSQ_ERR_ERRNO libmosquitto 2.0 already gives strerror(errno).
std::string why(int rc) { return mosquitto_strerror(rc); }

}  // namespace

struct MqttLink::Impl {
    boost::asio::any_io_executor executor;
    LinkEvents events;
    MqttConfig config;
    mosquitto* client = nullptr;
    // Handlers posted to the executor hold it weakly: once the link is gone they do nothing.
    std::shared_ptr<Impl*> self = std::make_shared<Impl*>(this);
    std::atomic<bool> up{false};
    std::atomic<bool> stopping{false};
    std::mutex mutex;
    std::condition_variable wake;
    // The loop thread's: a reason is told once, not at every retry; the broker's CONNACK refusal.
    std::string last_reported;
    std::string refusal;
    std::thread thread;

    ~Impl() {
        if (client) mosquitto_destroy(client);
    }

    template <typename F>
    void tell(F f) {
        boost::asio::post(executor, [weak = std::weak_ptr<Impl*>(self), f = std::move(f)]() mutable {
            if (auto alive = weak.lock()) f(**alive);
        });
    }

    void report_down(const std::string& reason) {
        const bool was_up = up.exchange(false);
        if (!was_up && reason == last_reported) return;
        last_reported = reason;
        tell([reason](Impl& impl) {
            if (impl.events.disconnected) impl.events.disconnected(reason);
        });
    }

    void pause(std::chrono::milliseconds delay) {
        std::unique_lock lock(mutex);
        wake.wait_for(lock, delay, [this] { return stopping.load(); });
    }

    void run();
    Status configure(const Will& will);
};

Status MqttLink::Impl::configure(const Will& will) {
    mosquitto_threaded_set(client, true);
    mosquitto_int_option(client, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
    mosquitto_max_inflight_messages_set(client, kInflight);
    if (!config.username.empty()) {
        const char* password = config.password.empty() ? nullptr : config.password.c_str();
        if (int rc = mosquitto_username_pw_set(client, config.username.c_str(), password); rc != MOSQ_ERR_SUCCESS)
            return make_error("mqtt_failed", "credentials: " + why(rc));
    }
    if (config.broker.tls) {
        int rc = config.ca_file.empty()
                     ? mosquitto_int_option(client, MOSQ_OPT_TLS_USE_OS_CERTS, 1)
                     : mosquitto_tls_set(client, config.ca_file.c_str(), nullptr, nullptr, nullptr, nullptr);
        if (rc != MOSQ_ERR_SUCCESS) return make_error("mqtt_failed", "TLS (" + config.ca_file.string() + "): " + why(rc));
    }
    if (int rc = mosquitto_will_set(client, will.topic.c_str(), static_cast<int>(will.payload.size()), will.payload.data(), 1, true);
        rc != MOSQ_ERR_SUCCESS)
        return make_error("mqtt_failed", "last will: " + why(rc));
    mosquitto_connect_callback_set(client, [](mosquitto*, void* obj, int rc) {
        auto& impl = *static_cast<Impl*>(obj);
        if (rc != 0) {  // the loop then fails, and run() reports this as the reason
            impl.refusal = std::string("the broker refused the connection: ") + mosquitto_connack_string(rc);
            return;
        }
        impl.up = true;
        impl.last_reported.clear();
        impl.tell([](Impl& i) {
            if (i.events.connected) i.events.connected();
        });
    });
    mosquitto_publish_callback_set(client, [](mosquitto*, void* obj, int mid) {
        static_cast<Impl*>(obj)->tell([mid](Impl& i) {
            if (i.events.acknowledged) i.events.acknowledged(mid);
        });
    });
    mosquitto_message_callback_set(client, [](mosquitto*, void* obj, const mosquitto_message* m) {
        std::string topic(m->topic);
        std::string payload(static_cast<const char*>(m->payload), static_cast<std::size_t>(m->payloadlen));
        static_cast<Impl*>(obj)->tell([topic = std::move(topic), payload = std::move(payload)](Impl& i) mutable {
            if (i.events.message) i.events.message(std::move(topic), std::move(payload));
        });
    });
    return Ok{};
}

// Connect, run, and after any failure wait and connect again, until stopping; then let the
// goodbye go out. mosquitto_loop_forever is not used: it returns for good after the errors it
// counts as fatal (a host name that does not resolve, a TLS failure); an appliance keeps trying.
void MqttLink::Impl::run() {
    auto delay = std::chrono::duration_cast<std::chrono::milliseconds>(kFirstRetry);
    bool connecting = true;
    bool first = true;
    std::chrono::steady_clock::time_point goodbye_deadline{};
    while (true) {
        if (stopping && goodbye_deadline == std::chrono::steady_clock::time_point{})
            goodbye_deadline = std::chrono::steady_clock::now() + kGoodbye;
        if (stopping && (connecting || std::chrono::steady_clock::now() > goodbye_deadline)) return;
        if (connecting) {
            const int rc = first ? mosquitto_connect_async(client, config.broker.host.c_str(), config.broker.port,
                                                           static_cast<int>(config.keepalive.count()))
                                 : mosquitto_reconnect_async(client);
            first = false;
            if (rc != MOSQ_ERR_SUCCESS) {
                report_down(why(rc));
                pause(delay);
                delay = std::min(delay * 2, std::chrono::duration_cast<std::chrono::milliseconds>(kLastRetry));
                continue;
            }
            connecting = false;
        }
        const int rc = mosquitto_loop(client, 100, 1);
        if (rc == MOSQ_ERR_SUCCESS) {
            if (up) delay = kFirstRetry;
            continue;
        }
        if (stopping) return;
        report_down(refusal.empty() ? why(rc) : std::exchange(refusal, {}));
        connecting = true;
        pause(delay);
        delay = std::min(delay * 2, std::chrono::duration_cast<std::chrono::milliseconds>(kLastRetry));
    }
}

Result<std::unique_ptr<MqttLink>> MqttLink::start(boost::asio::any_io_executor executor, const MqttConfig& config,
                                                  const Will& will, LinkEvents events) {
    init_library();
    auto impl = std::make_unique<Impl>();
    impl->executor = std::move(executor);
    impl->events = std::move(events);
    impl->config = config;
    impl->client = mosquitto_new(config.client_id.c_str(), true, impl.get());
    if (!impl->client) return make_error("mqtt_failed", std::string("mosquitto_new: ") + std::strerror(errno));
    if (auto configured = impl->configure(will); !configured) return configured.error();
    impl->thread = std::thread([raw = impl.get()] { raw->run(); });
    return std::unique_ptr<MqttLink>(new MqttLink(std::move(impl)));
}

MqttLink::MqttLink(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

MqttLink::~MqttLink() {
    impl_->self.reset();
    impl_->stopping = true;
    mosquitto_disconnect(impl_->client);
    impl_->wake.notify_all();
    impl_->thread.join();
}

Result<int> MqttLink::publish(const std::string& topic, std::string_view payload, int qos, bool retain) {
    if (!impl_->up) return make_error("mqtt_not_connected", "not connected to the broker");
    int mid = 0;
    const int rc = mosquitto_publish(impl_->client, &mid, topic.c_str(), static_cast<int>(payload.size()), payload.data(),
                                     qos, retain);
    if (rc == MOSQ_ERR_NO_CONN) return make_error("mqtt_not_connected", "not connected to the broker");
    if (rc != MOSQ_ERR_SUCCESS) return make_error("mqtt_failed", topic + ": " + why(rc));
    return mid;
}

Status MqttLink::subscribe(const std::string& pattern, int qos) {
    const int rc = mosquitto_subscribe(impl_->client, nullptr, pattern.c_str(), qos);
    if (rc != MOSQ_ERR_SUCCESS) return make_error(rc == MOSQ_ERR_NO_CONN ? "mqtt_not_connected" : "mqtt_failed", pattern + ": " + why(rc));
    return Ok{};
}

}  // namespace armd::mqtt
