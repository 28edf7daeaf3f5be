#pragma once

#include <cstdint>
#include <utility>

namespace wltcl::hardware {

// 32-bit values on the PC<->PLC link take two 16-bit Modbus registers. The S7-1200 stores them
// big-endian, high word first ("ABCD"); some robot controllers want the words swapped ("CDAB").
// We pack by hand because libmodbus 3.1.6's float setters in Debian 12 produce the wrong orders
// (../shared/docs/hardware-interface.md, section 4.3).
enum class WordOrder { HighWordFirst, LowWordFirst };

using RegisterPair = std::pair<std::uint16_t, std::uint16_t>;

RegisterPair packUint32(std::uint32_t value, WordOrder order);
std::uint32_t unpackUint32(RegisterPair registers, WordOrder order);

RegisterPair packFloat(float value, WordOrder order);
float unpackFloat(RegisterPair registers, WordOrder order);

RegisterPair packInt32(std::int32_t value, WordOrder order);
std::int32_t unpackInt32(RegisterPair registers, WordOrder order);

// The libmodbus version this binary was built against, e.g. "3.1.6".
const char* modbusLibraryVersion();

}  // namespace wltcl::hardware
