// GET /api/objects.csv streams: chunked, every row once after the header, and the server answers
// other requests while an export larger than the sockets can buffer is still being sent. Two
// exports run at once (the history reader's bound); a third is told to come back later.
#include <unistd.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http.hpp>
#include <gtest/gtest.h>

#include <array>
#include <limits>

#include "serve_process.hpp"
#include "store/store.hpp"

namespace armd::app::test {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;

// Far more than loopback's socket buffers hold (a few MB each way): the server cannot have
// written the whole export when the client has read its first chunk.
constexpr std::int64_t kRows = 200'000;

void fill(const std::filesystem::path& db) {
    auto store = store::Store::open(db.string());
    ASSERT_TRUE(store.ok()) << store.error().message;
    const auto job = store->create_job(2, "{}", store::Timestamp{});
    ASSERT_TRUE(job.ok());
    store::SortedObject object;
    object.job_id = job->id;
    object.mode = 2;
    object.raw_samples = {301, 305, 299};
    object.height_m = 0.022;
    object.distance_m = 0.116;
    object.confidence = 0.9;
    object.destination = "bucket_left";
    std::vector<store::SortedObject> objects(kRows, object);
    for (std::int64_t i = 0; i < kRows; ++i) objects[static_cast<std::size_t>(i)].time = store::Timestamp(std::chrono::seconds(i));
    ASSERT_TRUE(store->record_objects(objects).ok());
}

// The body as it arrives, line by line: the header row, the count of records and their ids' sum.
struct CsvReader {
    std::string header;
    std::int64_t records = 0;
    std::int64_t id_sum = 0;
    std::string line;

    void take(const char* data, std::size_t size) {
        for (const char* p = data; p < data + size; ++p) {
            line += *p;
            if (*p != '\n') continue;
            if (header.empty()) {
                header = line;
            } else {
                ++records;
                id_sum += std::stoll(line.substr(0, line.find(',')));
            }
            line.clear();
        }
    }
};

class Download {
public:
    Download(std::uint16_t port, const std::string& token) : socket_(io_) {
        socket_.connect({boost::asio::ip::make_address("127.0.0.1"), port});
        http::request<http::empty_body> request{http::verb::get, "/api/objects.csv?order=asc", 11};
        request.set(http::field::host, "127.0.0.1");
        request.set("X-Api-Key", token);
        http::write(socket_, request);
        parser_.body_limit(std::numeric_limits<std::uint64_t>::max());
        http::read_header(socket_, buffer_, parser_);
    }

    const http::response<http::buffer_body>& response() { return parser_.get(); }
    bool done() const { return parser_.is_done(); }

    // One read's worth of the body, or false on an error.
    bool read_some(CsvReader& into) {
        parser_.get().body().data = data_.data();
        parser_.get().body().size = data_.size();
        beast::error_code ec;
        http::read_some(socket_, buffer_, parser_, ec);
        if (ec && ec != http::error::need_buffer) return false;
        into.take(data_.data(), data_.size() - parser_.get().body().size);
        return true;
    }

private:
    boost::asio::io_context io_;
    boost::asio::ip::tcp::socket socket_;
    beast::flat_buffer buffer_;
    http::response_parser<http::buffer_body> parser_;
    std::array<char, 16 * 1024> data_{};
};

TEST(CsvExport, StreamsChunkedCompleteAndAnswersOthersMeanwhile) {
    const auto dir = std::filesystem::temp_directory_path() / ("armd-csv-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    ASSERT_NO_FATAL_FAILURE(fill(dir / "armd.db"));
    ServeProcess server({}, dir);

    Download download(server.port(), server.token());
    EXPECT_EQ(download.response().result_int(), 200u);
    EXPECT_TRUE(download.response().chunked());
    EXPECT_EQ(download.response()[http::field::content_length], "");
    CsvReader csv;
    while (csv.records == 0) ASSERT_TRUE(download.read_some(csv));
    ASSERT_FALSE(download.done());

    // The export is under way and cannot have been written out whole: another request is served.
    const auto status = server.get("/api/status");
    EXPECT_EQ(status.status, 200);
    const auto page = server.get("/api/objects?limit=1");
    EXPECT_EQ(page.json()["total"], kRows);
    const auto stats = server.get("/api/objects/stats");
    EXPECT_EQ(stats.json()["counts"]["total"], kRows);

    while (!download.done()) ASSERT_TRUE(download.read_some(csv));
    EXPECT_EQ(csv.header,
              "id,job_id,time_utc,mode,class,outcome,height_mm,distance_mm,confidence,destination,"
              "cycle_time_s,raw_samples\r\n");
    EXPECT_EQ(csv.records, kRows);
    EXPECT_EQ(csv.id_sum, kRows * (kRows + 1) / 2);  // every id once
    EXPECT_TRUE(csv.line.empty());                   // the last record is whole
}

TEST(CsvExport, AThirdExportIsBusyWhileTwoAreOpenAndOthersAreStillAnswered) {
    const auto dir = std::filesystem::temp_directory_path() / ("armd-csv-busy-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    ASSERT_NO_FATAL_FAILURE(fill(dir / "armd.db"));
    ServeProcess server({}, dir);

    // Neither client reads past its first records, so both exports stay open.
    Download first(server.port(), server.token());
    Download second(server.port(), server.token());
    CsvReader first_csv;
    CsvReader second_csv;
    while (first_csv.records == 0) ASSERT_TRUE(first.read_some(first_csv));
    while (second_csv.records == 0) ASSERT_TRUE(second.read_some(second_csv));

    const auto third = server.get("/api/objects.csv");
    EXPECT_EQ(third.status, 503);
    EXPECT_EQ(third.code(), "busy");
    Download fourth(server.port(), server.token());
    EXPECT_EQ(fourth.response().result_int(), 503u);
    EXPECT_EQ(fourth.response()["Retry-After"], "1");

    // The exports hold their slots, not the workers: queries and the status are still answered.
    EXPECT_EQ(server.get("/api/status").status, 200);
    EXPECT_EQ(server.get("/api/objects/stats?bin_mm=2").json()["counts"]["total"], kRows);
    EXPECT_FALSE(first.done());
    EXPECT_FALSE(second.done());
}

}  // namespace
}  // namespace armd::app::test
