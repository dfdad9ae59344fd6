#include "report/reference_values_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/read_file.h"

namespace shadecheck {
namespace {

using nlohmann::json;

std::vector<double> numbers(const JsonNode& node, std::size_t count) {
    if (node.arraySize() != count)
        node.fail("expected an array of " + std::to_string(count) + " numbers, got " +
                  JsonNode::shortDump(node.value()));
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(node.at(i).number());
    return out;
}

Vec3<double> direction(const JsonNode& node) {
    const auto n = numbers(node, 3);
    const Vec3<double> w{n[0], n[1], n[2]};
    if (std::abs(length(w) - 1.0) > 1e-6)
        node.fail("expected a unit vector (length within 1e-6 of 1), got " + JsonNode::shortDump(node.value()));
    return w;
}

std::vector<PinnedValue> readRecords(const JsonNode& root, const std::string& file) {
    root.requireObject();
    const JsonNode format = root.at("format");
    if (format.value() != kReferenceValuesFormat)
        format.fail(std::string("expected \"") + kReferenceValuesFormat + "\", got " +
                    JsonNode::shortDump(format.value()));
    const JsonNode version = root.at("version");
    if (version.value() != kReferenceValuesVersion)
        version.fail("expected " + std::to_string(kReferenceValuesVersion) + ", got " +
                     JsonNode::shortDump(version.value()));
    const JsonNode records = root.at("records");
    std::vector<PinnedValue> out;
    for (std::size_t i = 0; i < records.arraySize(); ++i) {
        const JsonNode record = records.at(i);
        record.requireObject();
        PinnedValue v;
        v.where = file + ": " + record.pointer();
        const JsonNode model = record.at("model");
        if (model.string().empty()) model.fail("expected a model name, got the empty string");
        v.model = model.string();
        if (record.has("parameters")) {
            const JsonNode parameters = record.at("parameters");
            parameters.requireObject();
            for (const auto& item : parameters.value().items()) {
                const JsonNode value = parameters.at(item.key());
                if (value.value().is_array()) {
                    const auto c = numbers(value, 3);
                    v.parameters.set(item.key(), Rgb<double>(c[0], c[1], c[2]));
                } else {
                    v.parameters.set(item.key(), value.number());
                }
            }
        }
        v.wi = direction(record.at("wi"));
        v.wo = direction(record.at("wo"));
        const auto value = numbers(record.at("value"), 3);
        v.value = {value[0], value[1], value[2]};
        out.push_back(std::move(v));
    }
    return out;
}

json vec(const Vec3<double>& w) { return json::array({w.x, w.y, w.z}); }

}  // namespace

std::vector<PinnedValue> readReferenceValues(const std::filesystem::path& path) {
    std::string text;
    try {
        text = readFileWhole(path, 256ull << 20);  // 64 pins per setting are a few hundred KiB
    } catch (const InputFileError& e) {
        throw ReferenceValuesError(e.what());
    }
    try {
        const json document = parseJsonDocument(text, path.string());
        return readRecords(JsonNode(document, path.string()), path.string());
    } catch (const JsonInputError& e) {
        throw ReferenceValuesError(e.what());
    }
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
