/**
 * @class   vtkScanlineSortFirst
 * @brief   Sort-first rendering of one image by several processes over a
 *          vtkMultiProcessController (private to vtkScanlineVolumeMapper).
 *
 * The processes split the image into row bands (slv::BandPartition), and
 * each renders its band from every triangle that covers it, whichever
 * process holds the grid (slv::SortFirst): exact for any overlap, and
 * bitwise identical to one process rendering all blocks. A frame, all
 * steps collective (every process of the controller calls each):
 * 1. ShareGrids: every process's grid summaries and scene bounds
 *    (AllGatherV, a few dozen bytes per grid);
 * 2. Render: each process transforms, culls and near-clips its own
 *    triangles and sends each band owner the ones covering its rows (one
 *    GatherV per owner); each renders its rows; the rows are gathered on
 *    process 0, which then holds the whole image; the band times are summed
 *    over the processes (AllReduce) to balance the next frame's bands.
 *
 * If one process cannot render (its message is out already), every
 * process returns false after the same collective calls, so none waits
 * for another. Messages are limited to 2^31 - 1 bytes (MPI's int counts):
 * a larger packet makes every process render nothing, with an error.
 */
#ifndef vtkScanlineSortFirst_h
#define vtkScanlineSortFirst_h

#include "vtkMultiProcessController.h" // For GetController (inline)
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include "slv/Renderer.h"
#include "slv/SortFirst.h"

#include <memory>
#include <vector>

class vtkMultiProcessController;

class vtkScanlineSortFirst : public vtkObject
{
public:
  static vtkScanlineSortFirst* New();
  vtkTypeMacro(vtkScanlineSortFirst, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetController(vtkMultiProcessController* c);
  vtkMultiProcessController* GetController() const { return this->Controller; }

  /// Step 1: `grids` and `keys` (vtkScanlineSceneBuilder::GetKeys) are this
  /// process's, `bounds` its scene bounds (empty: min > max). False on every
  /// process when `ok` is false on any.
  bool ShareGrids(const std::vector<const slv::Grid*>& grids,
    const std::vector<std::uint64_t>& keys, const double bounds[6], bool ok);
  /// After ShareGrids: the image's grid list on this process (its own grids
  /// and placeholders), its summaries, and the bounds of all scenes.
  const std::vector<const slv::Grid*>& GetFrameGrids() const { return this->FrameGrids; }
  const slv::GridList& GetGridList() const { return this->List; }
  /// Whether this process holds grid `g` of the image's list.
  bool Holds(std::size_t g) const;

  /// Step 2. `settings.tree` indexes this process's own grids (in key
  /// order). On process 0 `out` is the whole image; on the others only
  /// their rows are set. False on every process when any fails.
  /// `geometryKey` sums up what the triangles sent depend on (the view, the
  /// scene and its build, the culling, what each vertex carries): when it
  /// is the last frame's on every process (one AllReduce tells), nothing is
  /// exchanged and each process renders its rows again from the triangles
  /// it kept, e.g. after a transfer function edit.
  bool Render(const slv::ScreenTransform& xf, const slv::TransferTable& tf,
    const slv::RenderSettings& settings, const std::vector<double>& geometryKey, slv::Image& out,
    slv::RenderStats& stats, vtkObject* owner);
  /// The geometry key of a frame (see Render): the camera, the viewport and
  /// image sizes, the depth centre, the scene's and the gradients' build
  /// counts, the culling (crop box, k-d tree), shading, gradient opacity,
  /// the priority rule's cell sizes and, with `surfaces`, the lights and
  /// every surface's material (surfaces are lit per vertex before they are
  /// sent). Not the transfer function, the blend arithmetic or the threads.
  static std::vector<double> GeometryKey(const slv::Camera& camera, double viewportW,
    double viewportH, int imageW, int imageH, const slv::Vec3& centre, int sceneBuilds,
    int gradientBuilds, const slv::RenderSettings& settings,
    const std::vector<const slv::Grid*>& grids, bool surfaces);
  /// Whether the last Render reused the kept triangles (no exchange).
  bool GetLastReused() const { return this->LastReused; }

  ///@{
  /// The last Render's exchange: bytes this process sent to others and
  /// received from others (its own packet not counted), the seconds spent
  /// in the exchange and the row gather, this process's rows.
  vtkTypeInt64 GetLastBytesSent() const { return this->LastBytesSent; }
  vtkTypeInt64 GetLastBytesReceived() const { return this->LastBytesReceived; }
  double GetLastExchangeTime() const { return this->LastExchangeTime; }
  double GetLastGatherTime() const { return this->LastGatherTime; }
  double GetLastDistributeTime() const { return this->LastDistributeTime; }
  int GetLastFirstRow() const { return this->LastFirstRow; }
  int GetLastEndRow() const { return this->LastEndRow; }
  /// All processes' bytes sent, and the largest distribution, exchange and
  /// scan (Y-buckets and scan-lines) seconds of any process.
  vtkTypeInt64 GetLastBytesTotal() const { return this->LastBytesTotal; }
  const double* GetLastMaxTimes() const { return this->LastMaxTimes; }
  ///@}

protected:
  vtkScanlineSortFirst();
  ~vtkScanlineSortFirst() override;

private:
  vtkScanlineSortFirst(const vtkScanlineSortFirst&) = delete;
  void operator=(const vtkScanlineSortFirst&) = delete;

  bool AllOk(bool ok);
  /// Renders this process's rows of `bands` from KeptPackets, gathers them
  /// and sums the counters (`sent`: this process's distribution counts).
  bool Finish(const slv::ScreenTransform& xf, const slv::TransferTable& tf,
    const slv::RenderSettings& settings, const slv::BandPartition& bands, slv::Image& out,
    slv::RenderStats& stats, const slv::RenderStats& sent, vtkObject* owner);

  vtkSmartPointer<vtkMultiProcessController> Controller;
  slv::GridList List;
  std::vector<const slv::Grid*> FrameGrids;
  std::vector<std::unique_ptr<slv::Grid>> Placeholders;
  std::vector<double> BandCost; ///< last frame's seconds per band, all processes
  // The triangles this process received last, for the rows of Kept, and
  // the key they were made for (empty: none kept).
  std::vector<slv::TrianglePacket> KeptPackets;
  slv::BandPartition Kept;
  std::vector<double> KeptKey;
  slv::RenderStats KeptCounts; ///< the distribution's counts for Kept
  bool LastReused = false;
  int BandCostHeight = -1; ///< the image height BandCost is for
  vtkTypeInt64 LastBytesSent = 0, LastBytesReceived = 0, LastBytesTotal = 0;
  double LastMaxTimes[3] = { 0, 0, 0 };
  double LastExchangeTime = 0, LastGatherTime = 0, LastDistributeTime = 0;
  int LastFirstRow = 0, LastEndRow = 0;
};

#endif
