#include "io/json_duplicate_keys.h"

#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_reader.h"

namespace shadecheck {
namespace {

// A SAX pass that keeps, per open object, the keys seen, and per open array, the index reached.
class DuplicateFinder : public nlohmann::json_sax<nlohmann::json> {
public:
    std::optional<std::string> duplicate;

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override {
        enterValue();
        frames_.push_back({true, {}, ""});
        return true;
    }
    bool key(string_t& key) override {
        Frame& frame = frames_.back();
        frame.token = jsonPointerToken(key);
        if (!frame.keys.insert(key).second) {
            duplicate = path();
            return false;  // stop: the first one is enough
        }
        return true;
    }
    bool end_object() override {
        frames_.pop_back();
        return true;
    }
    bool start_array(std::size_t) override {
        enterValue();
        frames_.push_back({false, {}, ""});
        return true;
    }
    bool end_array() override {
        frames_.pop_back();
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

private:
    struct Frame {
        bool object;
        std::set<std::string> keys;
        std::string token;  // the current key, or the index of the current element
        long index = -1;
    };
    std::vector<Frame> frames_;

    // A value starts: in an array, it is the next element.
    void enterValue() {
        if (frames_.empty() || frames_.back().object) return;
        Frame& array = frames_.back();
        array.token = std::to_string(++array.index);
    }
    bool value() {
        enterValue();
        return true;
    }
    std::string path() const {
        std::string pointer;
        for (const Frame& f : frames_) pointer += "/" + f.token;
        return pointer;
    }
};

}  // namespace

std::optional<std::string> firstDuplicateKey(std::string_view text) {
    DuplicateFinder finder;
    nlohmann::json::sax_parse(text, &finder, nlohmann::json::input_format_t::json, false);
    return finder.duplicate;
}

}  // namespace shadecheck
