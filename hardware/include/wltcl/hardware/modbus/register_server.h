#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

typedef struct _modbus modbus_t;
typedef struct _modbus_mapping_t modbus_mapping_t;

namespace wltcl::hardware {

// A Modbus TCP server of 200 holding registers from address 0 on its own thread. It serves up
// to kMaximumClients connections at once, so that one silent or half-open client (a robot that
// rebooted, a pulled cable) cannot lock the others out: a connection idle for longer than the
// idle timeout is closed, TCP keepalive finds dead peers, and when all places are taken a new
// connection takes the place of the one idle longest. Port 0 picks a free port. The owners
// (our result server, the simulated PLC) shape its behaviour through hooks and share the
// registers under its lock.
class RegisterServer {
public:
    static constexpr int kRegisterCount = 200;
    static constexpr int kMaximumClients = 8;
    static constexpr int kDefaultIdleTimeoutMs = 5000;

    struct Hooks {
        // True refuses a write of `count` registers at `address` with an illegal-address exception.
        std::function<bool(int address, int count)> refuseWrite;
        // Serves only the read functions (FC03, FC04); every other function code is answered
        // with ILLEGAL FUNCTION, so no write path (FC05/06/15/16/22/23 ...) can reach a register.
        bool readOnly = false;
        // Runs before each reply, outside the lock (fault injection: late replies).
        std::function<void()> beforeReply;
        // True closes every connection (fault injection: a dropped link).
        std::function<bool()> dropConnection;
        // A connection that sends nothing for this long is closed.
        int idleTimeoutMs = kDefaultIdleTimeoutMs;
    };

    RegisterServer();
    ~RegisterServer();
    RegisterServer(const RegisterServer&) = delete;
    RegisterServer& operator=(const RegisterServer&) = delete;

    // Allocates the registers and listens; false with the reason in error().
    bool open(const std::string& address, int port);
    // Starts serving on the thread; call after open() once the registers are initialised.
    void start() { start(Hooks()); }
    void start(Hooks hooks);
    void close();
    int port() const { return port_; }
    const std::string& error() const { return error_; }

    // The registers; touch them only while holding lock().
    std::uint16_t* registers() const;
    std::unique_lock<std::mutex> lock() const { return std::unique_lock<std::mutex>(mutex_); }

private:
    struct Client;
    void serve();
    void acceptClient(std::vector<Client>& clients);
    // Reads and answers one request on the client's socket; false when the connection ended.
    bool serveRequest(Client& client, std::uint8_t* query);
    bool refused(const std::uint8_t* query) const;

    Hooks hooks_;
    modbus_t* context_ = nullptr;
    modbus_mapping_t* mapping_ = nullptr;
    int listenSocket_ = -1;
    int port_ = 0;
    std::string error_;
    mutable std::mutex mutex_;
    std::thread thread_;
    std::atomic<bool> running_{false};
};

}  // namespace wltcl::hardware
