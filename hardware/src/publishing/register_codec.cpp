#include "wltcl/hardware/publishing/register_codec.h"

#include <modbus.h>

#include <cstring>

namespace wltcl::hardware {

RegisterPair packUint32(std::uint32_t value, WordOrder order) {
    const auto high = static_cast<std::uint16_t>(value >> 16);
    const auto low = static_cast<std::uint16_t>(value & 0xFFFFu);
    return order == WordOrder::HighWordFirst ? RegisterPair{high, low} : RegisterPair{low, high};
}

std::uint32_t unpackUint32(RegisterPair registers, WordOrder order) {
    const auto [first, second] = registers;
    const std::uint32_t high = order == WordOrder::HighWordFirst ? first : second;
    const std::uint32_t low = order == WordOrder::HighWordFirst ? second : first;
    return (high << 16) | low;
}

RegisterPair packFloat(float value, WordOrder order) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return packUint32(bits, order);
}

float unpackFloat(RegisterPair registers, WordOrder order) {
    const std::uint32_t bits = unpackUint32(registers, order);
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

RegisterPair packInt32(std::int32_t value, WordOrder order) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return packUint32(bits, order);
}

std::int32_t unpackInt32(RegisterPair registers, WordOrder order) {
    const std::uint32_t bits = unpackUint32(registers, order);
    std::int32_t value = 0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

const char* modbusLibraryVersion() { return LIBMODBUS_VERSION_STRING; }

}  // namespace wltcl::hardware
