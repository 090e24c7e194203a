#include "vtkScanlineSortFirst.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <string>

vtkStandardNewMacro(vtkScanlineSortFirst);

namespace
{
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}
// MPI counts are ints: no message, and no process's received total, may
// reach 2^31 bytes.
constexpr long long kMaxMessage = INT_MAX;
} // namespace

vtkScanlineSortFirst::vtkScanlineSortFirst() = default;
vtkScanlineSortFirst::~vtkScanlineSortFirst() = default;

void vtkScanlineSortFirst::SetController(vtkMultiProcessController* c)
{
  if (this->Controller != c)
  {
    this->Controller = c;
    this->BandCost.clear();
    this->BandCostHeight = -1;
    this->KeptKey.clear();
    this->KeptPackets.clear();
    this->LastReused = false;
    this->LastBytesSent = this->LastBytesReceived = this->LastBytesTotal = 0;
    this->LastExchangeTime = this->LastGatherTime = this->LastDistributeTime = 0;
    this->LastFirstRow = this->LastEndRow = 0;
    this->Modified();
  }
}

bool vtkScanlineSortFirst::AllOk(bool ok)
{
  int mine = ok ? 1 : 0, all = 0;
  this->Controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

bool vtkScanlineSortFirst::Holds(std::size_t g) const
{
  return g < this->List.process.size() &&
         this->List.process[g] == this->Controller->GetLocalProcessId();
}

bool vtkScanlineSortFirst::ShareGrids(const std::vector<const slv::Grid*>& grids,
  const std::vector<std::uint64_t>& keys, const double bounds[6], bool ok)
{
  const int P = this->Controller->GetNumberOfProcesses();
  const int me = this->Controller->GetLocalProcessId();
  slv::ProcessGrids mine;
  mine.grids = slv::summarize(grids);
  mine.keys = keys;
  mine.keys.resize(grids.size(), 0);
  mine.bounds = slv::Box::fromBounds(bounds);
  std::vector<unsigned char> bytes;
  mine.serialize(bytes);
  // Each process's length and readiness, then the lists themselves.
  const long long head[2] = { static_cast<long long>(bytes.size()), ok ? 1 : 0 };
  std::vector<long long> heads(2 * P);
  this->Controller->AllGather(head, heads.data(), 2);
  std::vector<vtkIdType> lengths(P), offsets(P);
  vtkIdType total = 0;
  bool allOk = true;
  for (int p = 0; p < P; ++p)
  {
    lengths[p] = static_cast<vtkIdType>(heads[2 * p]);
    offsets[p] = total;
    total += lengths[p];
    allOk = allOk && heads[2 * p + 1] == 1;
  }
  if (!allOk)
    return false;
  if (total >= kMaxMessage)
  {
    vtkErrorMacro(
      "The grid lists of all processes take " << total << " bytes, beyond MPI's 2^31 - 1.");
    return false;
  }
  std::vector<unsigned char> all(static_cast<std::size_t>(total) + 1);
  this->Controller->AllGatherV(
    bytes.data(), all.data(), static_cast<vtkIdType>(bytes.size()), lengths.data(), offsets.data());
  std::vector<slv::ProcessGrids> per(P);
  for (int p = 0; p < P; ++p)
  {
    std::string error;
    if (!per[p].deserialize(all.data() + offsets[p], static_cast<std::size_t>(lengths[p]), error))
    {
      // The same bytes on every process: all stop here alike.
      vtkErrorMacro("The grid list of process " << p << " is unreadable (" << error << ").");
      return false;
    }
  }
  this->List = slv::mergeGridLists(per);
  this->Placeholders.clear();
  this->FrameGrids.clear();
  for (std::size_t g = 0; g < this->List.summaries.size(); ++g)
  {
    if (this->List.process[g] == me && this->List.local[g] < grids.size())
      this->FrameGrids.push_back(grids[this->List.local[g]]);
    else
    {
      this->Placeholders.push_back(slv::placeholderGrid(this->List.summaries[g]));
      this->FrameGrids.push_back(this->Placeholders.back().get());
    }
  }
  return true;
}

bool vtkScanlineSortFirst::Render(const slv::ScreenTransform& xf, const slv::TransferTable& tf,
  const slv::RenderSettings& settings, const std::vector<double>& geometryKey, slv::Image& out,
  slv::RenderStats& stats, vtkObject* owner)
{
  vtkMultiProcessController* c = this->Controller;
  const int P = c->GetNumberOfProcesses();
  const int me = c->GetLocalProcessId();
  const int height = xf.height();
  const auto start = Clock::now();

  // Nothing the triangles depend on changed anywhere: render the rows again
  // from the kept ones, exchanging nothing (bitwise equal to exchanging).
  const bool same = !this->KeptKey.empty() && geometryKey == this->KeptKey &&
                    this->Kept.processes() == P && this->Kept.height() == height;
  int changed = same ? 0 : 1, anyChanged = 1;
  c->AllReduce(&changed, &anyChanged, 1, vtkCommunicator::MAX_OP);
  this->LastReused = anyChanged == 0;
  if (this->LastReused)
  {
    this->LastBytesSent = this->LastBytesReceived = 0;
    this->LastDistributeTime = this->LastExchangeTime = 0;
    return this->Finish(xf, tf, settings, this->Kept, out, stats, this->KeptCounts, owner);
  }
  this->KeptKey.clear();
  this->KeptPackets.clear();

  // Last frame's band times balance this frame's bands (the same on every
  // process: they were summed over all of them).
  const slv::BandPartition bands = this->BandCostHeight == height
                                     ? slv::BandPartition::balanced(height, P, this->BandCost)
                                     : slv::BandPartition::even(height, P);
  std::vector<slv::TrianglePacket> packets;
  slv::RenderStats sent;
  slv::SortFirst::distribute(
    this->FrameGrids, this->List.summaries, xf, tf, settings, bands, packets, sent);
  // This process's own triangles stay as they are; the others' packets
  // go out as bytes.
  std::vector<std::vector<unsigned char>> wire(P);
  std::vector<long long> mySizes(P);
  slv::TrianglePacket own = std::move(packets[me]);
  for (int d = 0; d < P; ++d)
  {
    if (d == me)
      continue;
    packets[d].serialize(wire[d]);
    mySizes[d] = static_cast<long long>(wire[d].size());
    packets[d].clear();
  }
  packets.clear();
  this->LastDistributeTime = since(start);
  if (sent.tooManyTriangles)
    vtkErrorWithObjectMacro(owner, "Parallel rendering: this process's "
                                     << sent.triangles
                                     << " triangles exceed the 2^32 - 1 the mapper addresses.");
  if (!this->AllOk(!sent.tooManyTriangles))
    return false; // every process: an image without one process's grids would be wrong

  // sizes[p * P + d]: what process p sends process d.
  const auto exchangeStart = Clock::now();
  std::vector<long long> sizes(static_cast<std::size_t>(P) * P);
  c->AllGather(mySizes.data(), sizes.data(), P);
  long long biggest = 0;
  for (int d = 0; d < P; ++d)
  {
    long long into = 0;
    for (int p = 0; p < P; ++p)
      into += sizes[static_cast<std::size_t>(p) * P + d];
    biggest = std::max(biggest, into);
  }
  if (biggest >= kMaxMessage)
  {
    vtkErrorWithObjectMacro(owner, "Parallel rendering: a process would receive "
                                     << biggest
                                     << " bytes of triangles in one frame, beyond MPI's 2^31 - 1; "
                                        "nothing rendered. Use more processes or a smaller image.");
    return false;
  }
  std::vector<unsigned char> received;
  std::vector<vtkIdType> lengths(P), offsets(P);
  this->LastBytesSent = this->LastBytesReceived = 0;
  for (int d = 0; d < P; ++d)
  {
    vtkIdType total = 0;
    for (int p = 0; p < P; ++p)
    {
      lengths[p] = static_cast<vtkIdType>(sizes[static_cast<std::size_t>(p) * P + d]);
      offsets[p] = total;
      total += lengths[p];
    }
    if (d == me)
      received.assign(static_cast<std::size_t>(total) + 1, 0);
    unsigned char none = 0; // a valid address for an empty message
    c->GatherV(wire[d].empty() ? &none : wire[d].data(), d == me ? received.data() : nullptr,
      static_cast<vtkIdType>(wire[d].size()), lengths.data(), offsets.data(), d);
    if (d != me)
      this->LastBytesSent += static_cast<vtkTypeInt64>(wire[d].size());
    std::vector<unsigned char>().swap(wire[d]);
    if (d == me)
    {
      for (int p = 0; p < P; ++p)
        if (p != me)
          this->LastBytesReceived += static_cast<vtkTypeInt64>(lengths[p]);
      packets.resize(P);
      packets[me] = std::move(own);
      bool readable = true;
      for (int p = 0; p < P && readable; ++p)
      {
        if (p == me)
          continue;
        std::string error;
        readable = packets[p].deserialize(received.data() + offsets[p],
          static_cast<std::size_t>(lengths[p]), this->List.summaries.size(), error);
        if (!readable)
          vtkErrorWithObjectMacro(owner, "Parallel rendering: the triangles process "
                                           << p << " sent process " << me << " are unreadable ("
                                           << error << "); nothing rendered.");
      }
      if (!readable)
        packets.clear();
    }
  }
  std::vector<unsigned char>().swap(received);
  this->LastExchangeTime = since(exchangeStart);
  if (!this->AllOk(!packets.empty()))
    return false;

  this->KeptPackets = std::move(packets);
  this->Kept = bands;
  this->KeptCounts = sent;
  if (!this->Finish(xf, tf, settings, bands, out, stats, sent, owner))
    return false;
  this->KeptKey = geometryKey;
  return true;
}

bool vtkScanlineSortFirst::Finish(const slv::ScreenTransform& xf, const slv::TransferTable& tf,
  const slv::RenderSettings& settings, const slv::BandPartition& bands, slv::Image& out,
  slv::RenderStats& stats, const slv::RenderStats& sent, vtkObject* owner)
{
  vtkMultiProcessController* c = this->Controller;
  const int P = c->GetNumberOfProcesses();
  const int me = c->GetLocalProcessId();
  const int height = xf.height(), width = xf.width();
  std::vector<const slv::TrianglePacket*> in;
  for (const slv::TrianglePacket& p : this->KeptPackets)
    in.push_back(&p);
  this->LastFirstRow = bands.first[me];
  this->LastEndRow = bands.first[me + 1];
  slv::Image rows;
  slv::SortFirst::renderRows(
    this->List.summaries, in, xf, tf, settings, this->LastFirstRow, this->LastEndRow, rows, stats);
  if (stats.tooManyTriangles)
    vtkErrorWithObjectMacro(owner, "Parallel rendering: process "
                                     << me << " received " << stats.triangles
                                     << " triangles, beyond the 2^32 - 1 the mapper addresses.");
  if (!this->AllOk(!stats.tooManyTriangles))
    return false;

  // The rows, in process order, are the image in row order: gathered
  // straight into place on process 0.
  const auto gatherStart = Clock::now();
  const std::size_t row = 4 * static_cast<std::size_t>(width);
  std::vector<vtkIdType> lengths(P), offsets(P);
  for (int p = 0; p < P; ++p)
  {
    lengths[p] = static_cast<vtkIdType>(row * (bands.first[p + 1] - bands.first[p]));
    offsets[p] = static_cast<vtkIdType>(row * bands.first[p]);
  }
  out.width = width;
  out.height = height;
  if (me == 0)
    out.rgba.assign(row * height, 0.0f);
  float dummy = 0;
  const float* mine = rows.rgba.empty() ? &dummy : rows.rgba.data() + offsets[me];
  c->GatherV(
    mine, me == 0 ? out.rgba.data() : nullptr, lengths[me], lengths.data(), offsets.data(), 0);
  if (me != 0)
    out.rgba = std::move(rows.rgba); // its own rows, the others zero
  this->LastGatherTime = since(gatherStart);

  // Every process's band times, summed (each band has one owner), balance
  // the next frame; the counters become the whole image's.
  const int bandCount = static_cast<int>(stats.bandSeconds.size());
  this->BandCost.assign(bandCount, 0.0);
  if (bandCount > 0)
    c->AllReduce(
      stats.bandSeconds.data(), this->BandCost.data(), bandCount, vtkCommunicator::SUM_OP);
  this->BandCostHeight = height;
  stats.bandSeconds = this->BandCost;
  const long long counts[6] = { static_cast<long long>(sent.triangles),
    static_cast<long long>(stats.activeTriangles), static_cast<long long>(stats.fragments),
    static_cast<long long>(sent.culledTriangles), static_cast<long long>(sent.nearClippedTriangles),
    static_cast<long long>(this->LastBytesSent) };
  long long sums[6] = { 0, 0, 0, 0, 0, 0 };
  c->AllReduce(counts, sums, 6, vtkCommunicator::SUM_OP);
  this->LastBytesTotal = sums[5];
  // The slowest process's phases: what a frame waits for.
  const double phases[3] = { this->LastDistributeTime, this->LastExchangeTime,
    stats.bucketSeconds + stats.scanSeconds };
  c->AllReduce(phases, this->LastMaxTimes, 3, vtkCommunicator::MAX_OP);
  stats.triangles = static_cast<std::uint64_t>(sums[0]);
  stats.activeTriangles = static_cast<std::uint64_t>(sums[1]);
  stats.fragments = static_cast<std::uint64_t>(sums[2]);
  stats.culledTriangles = static_cast<std::uint64_t>(sums[3]);
  stats.nearClippedTriangles = static_cast<std::uint64_t>(sums[4]);
  stats.transformSeconds = sent.transformSeconds;
  stats.cullSeconds = sent.cullSeconds;
  return true;
}

void vtkScanlineSortFirst::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller.GetPointer() << "\n";
  os << indent << "Grids: " << this->List.summaries.size() << "\n";
  os << indent << "LastBytesSent: " << this->LastBytesSent << "\n";
  os << indent << "LastBytesReceived: " << this->LastBytesReceived << "\n";
  os << indent << "LastRows: [" << this->LastFirstRow << ", " << this->LastEndRow << ")\n";
}

std::vector<double> vtkScanlineSortFirst::GeometryKey(const slv::Camera& cam, double viewportW,
  double viewportH, int imageW, int imageH, const slv::Vec3& centre, int sceneBuilds,
  int gradientBuilds, const slv::RenderSettings& rs, const std::vector<const slv::Grid*>& grids,
  bool surfaces)
{
  const auto& factors = rs.gradientOpacity.factors;
  const bool gradientOpacity =
    std::any_of(factors.begin(), factors.end(), [](float f) { return f != 1.0f; });
  std::vector<double> key = { cam.position.x, cam.position.y, cam.position.z, cam.focalPoint.x,
    cam.focalPoint.y, cam.focalPoint.z, cam.viewUp.x, cam.viewUp.y, cam.viewUp.z, cam.viewAngle,
    double(cam.parallel), cam.parallelScale, cam.nearClip, viewportW, viewportH, double(imageW),
    double(imageH), centre.x, centre.y, centre.z, double(sceneBuilds), double(gradientBuilds),
    double(rs.shading.enabled), rs.shading.ambient, rs.shading.diffuse, rs.shading.specular,
    double(gradientOpacity), double(rs.blend),
    double(rs.overlap == slv::OverlapPolicy::Priority &&
           rs.priorityRule == slv::PriorityRule::FinestCell),
    double(rs.crop), double(rs.tree != nullptr), double(surfaces) };
  // A general projection (window centre, off-axis, stereo, explicit matrix):
  // its frame and image map move the triangles as the fields above do.
  const slv::Projection& pr = cam.projection;
  key.insert(key.end(), { double(pr.enabled), pr.right.x, pr.right.y, pr.right.z, pr.up.x, pr.up.y,
                          pr.up.z, pr.direction.x, pr.direction.y, pr.direction.z });
  key.insert(key.end(), pr.ndc, pr.ndc + 6);
  for (double v : rs.cropBox.lo)
    key.push_back(rs.crop ? v : 0);
  for (double v : rs.cropBox.hi)
    key.push_back(rs.crop ? v : 0);
  if (surfaces)
  {
    for (const slv::Light& l : rs.lights)
      key.insert(key.end(),
        { l.direction.x, l.direction.y, l.direction.z, l.colour.x, l.colour.y, l.colour.z });
    for (const slv::Grid* g : grids)
      if (g->surface)
      {
        const slv::SurfaceMaterial& m = g->surface->material;
        key.insert(
          key.end(), { m.colour.r, m.colour.g, m.colour.b, m.colour.a, double(m.pointColours),
                       m.opacity, m.ambient, m.diffuse, m.specular, m.specularPower,
                       m.specularColour.x, m.specularColour.y, m.specularColour.z });
      }
  }
  return key;
}
