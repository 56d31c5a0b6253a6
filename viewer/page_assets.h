// The files a viewer page is made of, compiled in (embed_assets.py): the
// page template (page_template.html) and three.js (third_party/threejs).
#ifndef VAMRMP_VIEWER_PAGE_ASSETS_H_
#define VAMRMP_VIEWER_PAGE_ASSETS_H_

namespace vamrmp {
namespace viewer_internal {

extern const char kPageTemplate[];
extern const char kThreeJs[];

}  // namespace viewer_internal
}  // namespace vamrmp

#endif  // VAMRMP_VIEWER_PAGE_ASSETS_H_
