#include "report/reference_values_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/json_duplicate_keys.h"
#include "io/read_file.h"

namespace shadecheck {
namespace {

using nlohmann::json;

struct Reader {
    std::string file;

    [[noreturn]] void fail(const std::string& path, const std::string& what, const json* value) const {
        std::string shown = value ? value->dump() : "nothing";
        if (shown.size() > 80) shown = shown.substr(0, 77) + "...";
        throw ReferenceValuesError(file + ": " + path + ": " + what + ", got " + shown);
    }
    const json& member(const json& object, const std::string& path, const char* name) const {
        auto it = object.find(name);
        if (it == object.end()) fail(path + "." + name, "missing", nullptr);
        return *it;
    }
    double number(const json& v, const std::string& path) const {
        if (!v.is_number()) fail(path, "expected a number", &v);
        double d = v.get<double>();
        if (!std::isfinite(d)) fail(path, "expected a finite number", &v);
        return d;
    }
    std::vector<double> numbers(const json& v, const std::string& path, std::size_t count) const {
        if (!v.is_array() || v.size() != count) fail(path, "expected an array of " + std::to_string(count) + " numbers", &v);
        std::vector<double> out;
        for (std::size_t i = 0; i < count; ++i) out.push_back(number(v[i], path + "[" + std::to_string(i) + "]"));
        return out;
    }
    Vec3<double> direction(const json& v, const std::string& path) const {
        auto n = numbers(v, path, 3);
        Vec3<double> w{n[0], n[1], n[2]};
        if (std::abs(length(w) - 1.0) > 1e-6) fail(path, "expected a unit vector (length within 1e-6 of 1)", &v);
        return w;
    }
};

json vec(const Vec3<double>& w) { return json::array({w.x, w.y, w.z}); }

}  // namespace

std::vector<PinnedValue> readReferenceValues(const std::filesystem::path& path) {
    Reader reader{path.string()};
    std::string text;
    try {
        text = readFileWhole(path, 256ull << 20);  // 64 pins per setting are a few hundred KiB
    } catch (const InputFileError& e) {
        throw ReferenceValuesError(e.what());
    }
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& e) {
        throw ReferenceValuesError(path.string() + ": not JSON: " + e.what());
    }
    if (const auto duplicate = firstDuplicateKey(text))
        throw ReferenceValuesError(path.string() + ": " + *duplicate +
                                   kDuplicateKeyProblem);
    if (!document.is_object()) reader.fail("$", "expected an object", &document);
    const json& format = reader.member(document, "$", "format");
    if (format != kReferenceValuesFormat)
        reader.fail("$.format", std::string("expected \"") + kReferenceValuesFormat + "\"", &format);
    const json& version = reader.member(document, "$", "version");
    if (version != kReferenceValuesVersion)
        reader.fail("$.version", "expected " + std::to_string(kReferenceValuesVersion), &version);
    const json& records = reader.member(document, "$", "records");
    if (!records.is_array()) reader.fail("$.records", "expected an array", &records);
    std::vector<PinnedValue> out;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const std::string at = "$.records[" + std::to_string(i) + "]";
        const json& record = records[i];
        if (!record.is_object()) reader.fail(at, "expected an object", &record);
        PinnedValue v;
        v.where = path.string() + ": " + at;
        const json& model = reader.member(record, at, "model");
        if (!model.is_string() || model.get<std::string>().empty()) reader.fail(at + ".model", "expected a model name", &model);
        v.model = model.get<std::string>();
        if (auto p = record.find("parameters"); p != record.end()) {
            if (!p->is_object()) reader.fail(at + ".parameters", "expected an object of name: number or [r, g, b]", &*p);
            for (const auto& [name, value] : p->items()) {
                const std::string where = at + ".parameters." + name;
                if (value.is_array()) {
                    auto c = reader.numbers(value, where, 3);
                    v.parameters.set(name, Rgb<double>(c[0], c[1], c[2]));
                } else {
                    v.parameters.set(name, reader.number(value, where));
                }
            }
        }
        v.wi = reader.direction(reader.member(record, at, "wi"), at + ".wi");
        v.wo = reader.direction(reader.member(record, at, "wo"), at + ".wo");
        auto value = reader.numbers(reader.member(record, at, "value"), at + ".value", 3);
        v.value = {value[0], value[1], value[2]};
        out.push_back(std::move(v));
    }
    return out;
}

std::string referenceValuesJson(const std::vector<PinnedValue>& values) {
    json records = json::array();
    for (const auto& v : values) {
        json parameters = json::object();
        for (const auto& e : v.parameters.entries()) {
            if (e.kind == ParameterKind::Color) parameters[e.name] = json::array({e.value.r, e.value.g, e.value.b});
            else parameters[e.name] = e.value.r;
        }
        records.push_back({{"model", v.model},
                           {"parameters", parameters},
                           {"wi", vec(v.wi)},
                           {"wo", vec(v.wo)},
                           {"value", json::array({v.value.r, v.value.g, v.value.b})}});
    }
    // nlohmann writes doubles with the shortest digits that read back to the same value.
    json document = {{"format", kReferenceValuesFormat}, {"version", kReferenceValuesVersion}, {"records", records}};
    return document.dump(1) + "\n";
}

void writeReferenceValues(const std::filesystem::path& path, const std::vector<PinnedValue>& values) {
    writeFileAtomically(path, referenceValuesJson(values));
}

}  // namespace shadecheck
