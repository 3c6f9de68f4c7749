// Grammar (netCDF "classic format specification"):
//   header   = 'C' 'D' 'F' version numrecs dim_list gatt_list var_list
//   dim_list = ABSENT | NC_DIMENSION(10) nelems dim*      dim  = name length
//   att_list = ABSENT | NC_ATTRIBUTE(12) nelems attr*     attr = name nc_type nelems values
//   var_list = ABSENT | NC_VARIABLE(11)  nelems var*      var  = name nelems dimid* att_list
//                                                                nc_type vsize begin
// Integers are big-endian; counts and sizes are 4 bytes (8 in CDF-5), begin is 4 bytes in CDF-1
// and 8 in CDF-2/5; names and values are padded to 4 bytes.
#include "io/netcdf_header.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "util/errors.hpp"

namespace hexsmooth {
namespace {

constexpr uint64_t kMaxName = 256;  // NC_MAX_NAME

// The header is read through this bounded cursor; no read goes past what the file holds.
class HeaderReader {
 public:
  HeaderReader(std::string path, std::vector<unsigned char> bytes, uint64_t file_size, int version)
      : path_(std::move(path)), bytes_(std::move(bytes)), file_size_(file_size), v_(version) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ": broken netCDF header at byte " + std::to_string(pos_) + ": " +
                     what);
  }
  uint64_t remaining() const { return file_size_ - pos_; }
  uint64_t u(int bytes) {
    if (pos_ + bytes > bytes_.size()) fail("the header ends early");
    uint64_t v = 0;
    for (int b = 0; b < bytes; ++b) v = (v << 8) | bytes_[pos_++];
    return v;
  }
  uint64_t count() { return u(v_ == 5 ? 8 : 4); }  // nelems, dimension lengths, vsize
  uint64_t offset() { return u(v_ == 1 ? 4 : 8); }
  // Skips n bytes padded to 4, after checking they are inside the file.
  void skip_padded(uint64_t n, const char* what) {
    const uint64_t padded = n + (4 - n % 4) % 4;
    if (n > remaining() || padded > remaining())
      fail(std::string(what) + " of " + std::to_string(n) + " bytes runs past the end of the file");
    pos_ += padded;
  }
  // Names longer than NC_MAX_NAME overflow the library's name buffers (nc_inq_attname copies
  // the whole name into the caller's NC_MAX_NAME + 1 bytes: found by fuzz_exodus).
  void name(const char* what) {
    const uint64_t n = count();
    if (n > kMaxName)
      fail(std::string(what) + " of " + std::to_string(n) + " bytes, longer than netCDF's " +
           std::to_string(kMaxName));
    skip_padded(n, what);
  }
  int version() const { return v_; }
  uint64_t position() const { return pos_; }
  uint64_t file_size() const { return file_size_; }

 private:
  std::string path_;
  std::vector<unsigned char> bytes_;  // the first bytes of the file (the header lies in them)
  uint64_t file_size_;
  size_t pos_ = 4;
  int v_;
};

constexpr uint64_t kAbsent = 0, kDimension = 10, kVariable = 11, kAttribute = 12;

uint64_t padded4(uint64_t n) { return n + (4 - n % 4) % 4; }

int type_bytes(uint64_t nc_type) {
  switch (nc_type) {
    case 1:
    case 2:
    case 7:
      return 1;  // byte, char, ubyte
    case 3:
    case 8:
      return 2;  // short, ushort
    case 4:
    case 5:
    case 9:
      return 4;  // int, float, uint
    case 6:
    case 10:
    case 11:
      return 8;  // double, int64, uint64
    default:
      return 0;
  }
}

// A list's count, refusing more entries than the rest of the file could hold at min_bytes each.
uint64_t list_count(HeaderReader& in, uint64_t expected_tag, const char* what, int min_bytes) {
  const uint64_t tag = in.u(4);
  const uint64_t n = in.count();
  if (tag == kAbsent && n == 0) return 0;
  if (tag != expected_tag) in.fail(std::string("expected the ") + what + " list");
  if (n > in.remaining() / min_bytes)
    in.fail(std::to_string(n) + " " + what + "s cannot fit in the rest of the file");
  return n;
}

void attributes(HeaderReader& in) {
  const uint64_t n = list_count(in, kAttribute, "attribute", 12);
  for (uint64_t a = 0; a < n; ++a) {
    in.name("an attribute name");
    const int bytes = type_bytes(in.u(4));
    if (bytes == 0) in.fail("unknown attribute type");
    const uint64_t values = in.count();
    if (values > in.remaining() / bytes) in.fail("attribute values run past the end of the file");
    in.skip_padded(values * bytes, "attribute values");
  }
}

}  // namespace

uint64_t check_netcdf_header(const std::string& path, uint64_t file_size) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return 0;  // the library's open names the failure
  // The header is at the start; 64 MiB covers any header a mesher writes (every step below is
  // bounded by the bytes read, and a longer header is refused as ending early).
  std::vector<unsigned char> bytes(std::min<uint64_t>(file_size, uint64_t(64) << 20));
  const size_t got = std::fread(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  bytes.resize(got);
  if (got < 4 || bytes[0] != 'C' || bytes[1] != 'D' || bytes[2] != 'F') return 0;  // not classic
  const int version = bytes[3];
  if (version != 1 && version != 2 && version != 5)
    throw InputError(path + ": netCDF classic version " + std::to_string(version) +
                     " is unknown (1, 2 or 5)");
  HeaderReader in(path, std::move(bytes), got, version);
  const uint64_t numrecs = in.count();

  const uint64_t ndims = list_count(in, kDimension, "dimension", 8);
  std::vector<uint64_t> dim_len(ndims);
  for (uint64_t d = 0; d < ndims; ++d) {
    in.name("a dimension name");
    dim_len[d] = in.count();
  }
  attributes(in);
  const uint64_t nvars = list_count(in, kVariable, "variable", 24);
  uint64_t data = 0, records_bytes = 0;  // padded bytes of the fixed variables; of one record
  bool overflow = false;                 // sizes that wrap come only from a corrupt file
  for (uint64_t v = 0; v < nvars; ++v) {
    in.name("a variable name");
    const uint64_t rank = in.count();
    if (rank > in.remaining() / 4) in.fail("a variable's dimensions run past the end of the file");
    bool record = false;
    uint64_t values = 1;  // per record for record variables
    for (uint64_t r = 0; r < rank; ++r) {
      const uint64_t id = in.u(version == 5 ? 8 : 4);
      if (id >= ndims) in.fail("a variable refers to dimension " + std::to_string(id));
      if (dim_len[id] == 0) {
        if (r != 0) in.fail("the record dimension is not a variable's first");
        record = true;
        continue;
      }
      if (values > in.file_size() / dim_len[id]) in.fail("a variable is larger than the file");
      values *= dim_len[id];
    }
    attributes(in);
    const int bytes = type_bytes(in.u(4));
    if (bytes == 0) in.fail("unknown variable type");
    in.count();  // vsize: recomputed by the library
    const uint64_t begin = in.offset();
    if (values > in.file_size() / bytes) in.fail("a variable is larger than the file");
    const uint64_t extent = values * bytes;  // bytes per record for record variables
    if (begin > in.file_size() || extent > in.file_size())
      in.fail("a variable's data lies past the end of the file");
    if (record && extent > 0 && numrecs != 0xFFFFFFFFu && numrecs > in.file_size() / extent)
      in.fail(std::to_string(numrecs) + " records cannot fit in the file");
    uint64_t& sum = record ? records_bytes : data;
    overflow |= __builtin_add_overflow(sum, padded4(extent), &sum);
  }
  uint64_t need = 0, records = 0;
  overflow |= __builtin_mul_overflow(numrecs == 0xFFFFFFFFu ? 0 : numrecs, records_bytes, &records);
  overflow |= __builtin_add_overflow(in.position(), data, &need);
  overflow |= __builtin_add_overflow(need, records, &need);
  return overflow ? UINT64_MAX : need;
}

}  // namespace hexsmooth
