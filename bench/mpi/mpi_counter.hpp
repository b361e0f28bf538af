#pragma once
// Counts of the MPI calls a benchmark program makes, through the MPI profiling interface:
// include this header in ONE translation unit of the program. Its MPI_Send / Isend / Irsend /
// Sendrecv / Send_init / Allreduce / Reduce / Bcast / Barrier / Allgather(v) / Alltoall
// definitions count and forward to PMPI_*. The executable's definitions also serve the calls
// that shared libraries make (libHYPRE resolves MPI_* to the first definition in the global
// scope, the executable's; the program links with ENABLE_EXPORTS so that they are exported).
// Each call is booked by its caller: `hypre` when the return address lies in libHYPRE, `own`
// otherwise (this program and the cgcm static libraries), and point-to-point sends of `own`
// further by tag (cgcm's halos use fixed tags: CellHalo 7401, MpiHalo 7301/7302, the hypre
// wrapper's upper faces 7150-7152). A message is one send; bytes its payload (count x type
// size); a send to the process itself is booked apart (`self_*`), it never leaves the process.
// Persistent sends are counted once per MPI_Send_init (not per MPI_Start).
#include <dlfcn.h>
#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace mpi_counter {

struct P2p {
  std::uint64_t messages = 0, bytes = 0, self_messages = 0, self_bytes = 0;
};
struct Book {
  P2p p2p;                        // every point-to-point send of this caller
  std::uint64_t allreduces = 0;   // MPI_Allreduce calls
  std::uint64_t allreduce_bytes = 0;
  std::uint64_t other_collectives = 0;  // Reduce, Bcast, Barrier, Allgather(v), Alltoall
  std::uint64_t persistent_inits = 0;   // MPI_Send_init calls (their sends are not counted)
};
struct Counts {
  Book hypre, own;
  P2p cell_halo, dem_halo, hypre_wrapper, other_tag;  // own point-to-point sends by tag
};

inline Counts& counts() {
  static Counts c;
  return c;
}

// Whether a return address lies in libHYPRE; dladdr once per call site (a symbol lookup per
// MPI call slowed the timed loops of coupled_scene several times over).
inline bool from_hypre(const void* ret) {
  static std::unordered_map<const void*, bool> known;
  if (const auto it = known.find(ret); it != known.end()) return it->second;
  Dl_info info;
  const bool h = dladdr(ret, &info) != 0 && info.dli_fname != nullptr && std::strstr(info.dli_fname, "HYPRE") != nullptr;
  known.emplace(ret, h);
  return h;
}

inline void book_p2p(P2p& p, bool self, std::uint64_t bytes) {
  if (self) {
    ++p.self_messages;
    p.self_bytes += bytes;
  } else {
    ++p.messages;
    p.bytes += bytes;
  }
}

inline void send(const void* ret, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm) {
  int size = 0, rank = -1;
  PMPI_Type_size(type, &size);
  PMPI_Comm_rank(comm, &rank);
  const bool self = dest == rank;
  const std::uint64_t bytes = static_cast<std::uint64_t>(count) * static_cast<std::uint64_t>(size);
  Counts& c = counts();
  const bool h = from_hypre(ret);
  book_p2p(h ? c.hypre.p2p : c.own.p2p, self, bytes);
  if (h) return;
  if (tag == 7401) book_p2p(c.cell_halo, self, bytes);
  else if (tag == 7301 || tag == 7302) book_p2p(c.dem_halo, self, bytes);
  else if (tag >= 7150 && tag <= 7152) book_p2p(c.hypre_wrapper, self, bytes);
  else book_p2p(c.other_tag, self, bytes);
}

inline Book& book(const void* ret) { return from_hypre(ret) ? counts().hypre : counts().own; }

}  // namespace mpi_counter

extern "C" {

int MPI_Send(const void* buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm) {
  mpi_counter::send(__builtin_return_address(0), count, type, dest, tag, comm);
  return PMPI_Send(buf, count, type, dest, tag, comm);
}
int MPI_Isend(const void* buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm, MPI_Request* req) {
  mpi_counter::send(__builtin_return_address(0), count, type, dest, tag, comm);
  return PMPI_Isend(buf, count, type, dest, tag, comm, req);
}
int MPI_Irsend(const void* buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm, MPI_Request* req) {
  mpi_counter::send(__builtin_return_address(0), count, type, dest, tag, comm);
  return PMPI_Irsend(buf, count, type, dest, tag, comm, req);
}
int MPI_Send_init(const void* buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm, MPI_Request* req) {
  ++mpi_counter::book(__builtin_return_address(0)).persistent_inits;
  return PMPI_Send_init(buf, count, type, dest, tag, comm, req);
}
int MPI_Sendrecv(const void* sbuf, int scount, MPI_Datatype stype, int dest, int stag, void* rbuf, int rcount,
                 MPI_Datatype rtype, int source, int rtag, MPI_Comm comm, MPI_Status* status) {
  mpi_counter::send(__builtin_return_address(0), scount, stype, dest, stag, comm);
  return PMPI_Sendrecv(sbuf, scount, stype, dest, stag, rbuf, rcount, rtype, source, rtag, comm, status);
}
int MPI_Allreduce(const void* sbuf, void* rbuf, int count, MPI_Datatype type, MPI_Op op, MPI_Comm comm) {
  int size = 0;
  PMPI_Type_size(type, &size);
  mpi_counter::Book& b = mpi_counter::book(__builtin_return_address(0));
  ++b.allreduces;
  b.allreduce_bytes += static_cast<std::uint64_t>(count) * static_cast<std::uint64_t>(size);
  return PMPI_Allreduce(sbuf, rbuf, count, type, op, comm);
}
int MPI_Reduce(const void* sbuf, void* rbuf, int count, MPI_Datatype type, MPI_Op op, int root, MPI_Comm comm) {
  ++mpi_counter::book(__builtin_return_address(0)).other_collectives;
  return PMPI_Reduce(sbuf, rbuf, count, type, op, root, comm);
}
int MPI_Bcast(void* buf, int count, MPI_Datatype type, int root, MPI_Comm comm) {
  ++mpi_counter::book(__builtin_return_address(0)).other_collectives;
  return PMPI_Bcast(buf, count, type, root, comm);
}
int MPI_Barrier(MPI_Comm comm) {
  ++mpi_counter::book(__builtin_return_address(0)).other_collectives;
  return PMPI_Barrier(comm);
}
int MPI_Allgather(const void* sbuf, int scount, MPI_Datatype stype, void* rbuf, int rcount, MPI_Datatype rtype,
                  MPI_Comm comm) {
  ++mpi_counter::book(__builtin_return_address(0)).other_collectives;
  return PMPI_Allgather(sbuf, scount, stype, rbuf, rcount, rtype, comm);
}
int MPI_Allgatherv(const void* sbuf, int scount, MPI_Datatype stype, void* rbuf, const int rcounts[], const int displs[],
                   MPI_Datatype rtype, MPI_Comm comm) {
  ++mpi_counter::book(__builtin_return_address(0)).other_collectives;
  return PMPI_Allgatherv(sbuf, scount, stype, rbuf, rcounts, displs, rtype, comm);
}
int MPI_Alltoall(const void* sbuf, int scount, MPI_Datatype stype, void* rbuf, int rcount, MPI_Datatype rtype,
                 MPI_Comm comm) {
  ++mpi_counter::book(__builtin_return_address(0)).other_collectives;
  return PMPI_Alltoall(sbuf, scount, stype, rbuf, rcount, rtype, comm);
}

}  // extern "C"
