#pragma once
// One open connection to a board, whatever carries it (serial port, pty, TCP). The link only
// needs to read some bytes, write a whole buffer and close; handlers run on the stream's
// executor.
#include <boost/asio/buffer.hpp>
#include <boost/asio/write.hpp>
#include <boost/system/error_code.hpp>
#include <functional>
#include <string>

namespace armd::device {

class ByteStream {
public:
    using ReadHandler = std::function<void(boost::system::error_code, std::size_t)>;
    using WriteHandler = std::function<void(boost::system::error_code)>;

    virtual ~ByteStream() = default;
    virtual void async_read_some(boost::asio::mutable_buffer buffer, ReadHandler handler) = 0;
    // The buffer must live until the handler runs.
    virtual void async_write(boost::asio::const_buffer buffer, WriteHandler handler) = 0;
    virtual void close() = 0;
    // What it is, for messages: the path or URL.
    virtual const std::string& name() const = 0;
};

// Any Asio stream (posix::stream_descriptor, ip::tcp::socket) as a ByteStream.
template <typename Stream>
class AsioByteStream : public ByteStream {
public:
    AsioByteStream(Stream stream, std::string name) : stream_(std::move(stream)), name_(std::move(name)) {}

    void async_read_some(boost::asio::mutable_buffer buffer, ReadHandler handler) override {
        stream_.async_read_some(buffer, std::move(handler));
    }
    void async_write(boost::asio::const_buffer buffer, WriteHandler handler) override {
        boost::asio::async_write(stream_, buffer,
                                 [handler = std::move(handler)](auto ec, std::size_t) { handler(ec); });
    }
    void close() override {
        boost::system::error_code ignored;
        stream_.close(ignored);
    }
    const std::string& name() const override { return name_; }

protected:
    Stream stream_;
    std::string name_;
};

}  // namespace armd::device
