// AddressSanitizer defaults for every executable that makes a deckhand::dds Participant (its
// constructor calls keep_sanitizer_defaults(), so the linker keeps this object and its
// definition overrides libasan's weak one); only in an ASan build (__SANITIZE_ADDRESS__).
//
// new_delete_type_mismatch=0: a bug inside Fast DDS 2.9 (Debian 12's libfastrtps 2.9.1, not
// instrumented), not in Deckhand. With statistics compiled in, the RTPSReader/RTPSWriter
// constructor allocates a StatisticsReaderAncillary / StatisticsWriterAncillary (64 bytes)
// and the destructor deletes it through a std::unique_ptr<StatisticsAncillary> (56 bytes),
// a base without a virtual destructor: ASan reports new-delete-type-mismatch whenever a
// reader or writer is deleted, both stacks entirely inside libfastrtps (StatisticsReaderImpl
// ctor -> RTPSReader::~RTPSReader). Later Fast DDS releases give StatisticsAncillary a virtual
// destructor. ASan has no suppression-file entry for this report class, only the flag, so it
// is off in the binaries that link Fast DDS and stays on in all others. The environment's
// ASAN_OPTIONS still overrides it.
namespace deckhand::dds::detail {
void keep_sanitizer_defaults() noexcept {}
}  // namespace deckhand::dds::detail

#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __asan_default_options();
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
#endif
