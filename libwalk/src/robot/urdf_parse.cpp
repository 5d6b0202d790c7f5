#include "walk/core/robot/urdf_parse.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "walk/core/error.hpp"
#include "walk/core/text/number_text.hpp"

namespace walk {
namespace {

// A name or message from the input, cut so that an error never echoes a huge value.
std::string cut(const std::string& text, std::size_t max = 80) {
  return text.size() <= max ? text : text.substr(0, max) + "...(" + std::to_string(text.size()) +
                                         " characters)";
}

// Collects urdfdom's console_bridge messages during one parse so they can go into the error.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) {
        messages += "; ";
      }
      messages += cut(text, 300);
    }
    errors = errors || level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR;
  }
  std::string messages;
  bool errors = false;  ///< urdfdom reported an error (it may still return a model)
};

std::mutex& consoleMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string number(double v) {
  char text[text::kNumberTextMax];
  return std::string(text, text::writeShortest(text, v));
}

int lineAt(const std::string& xml, std::size_t pos) {
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(
                                                                        std::min(pos, xml.size())),
                                         '\n'));
}

// Size, NUL bytes and element nesting depth of the text, by one iterative pass over its markup
// (comments, CDATA, processing instructions and declarations skipped; quotes respected inside
// tags). Counts every opened element, so it never sees less nesting than a parser would.
void checkTextShape(const std::string& xml, const std::string& source) {
  const UrdfLimits& limits = kUrdfLimits;
  if (xml.size() > limits.max_bytes) {
    throw Error(source + ": URDF text of " + std::to_string(xml.size()) +
                " bytes is larger than the limit of " + std::to_string(limits.max_bytes) + " bytes");
  }
  if (const std::size_t nul = xml.find('\0'); nul != std::string::npos) {
    throw Error(source + ": line " + std::to_string(lineAt(xml, nul)) +
                ": NUL character in the URDF text");
  }
  const auto fail = [&](std::size_t pos, const std::string& what) {
    throw Error(source + ": line " + std::to_string(lineAt(xml, pos)) + ": " + what);
  };
  const auto skipPast = [&](std::size_t from, std::size_t at, const char* end) {
    const std::size_t k = xml.find(end, from);
    if (k == std::string::npos) {
      fail(at, std::string("unterminated markup (no '") + end + "')");
    }
    return k + std::char_traits<char>::length(end);
  };
  int depth = 0;
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    const std::size_t lt = i;
    if (xml.compare(lt, 4, "<!--") == 0) {
      i = skipPast(lt + 4, lt, "-->");
    } else if (xml.compare(lt, 9, "<![CDATA[") == 0) {
      i = skipPast(lt + 9, lt, "]]>");
    } else if (xml.compare(lt, 2, "<?") == 0) {
      i = skipPast(lt + 2, lt, "?>");
    } else if (xml.compare(lt, 2, "<!") == 0) {
      i = skipPast(lt + 2, lt, ">");
    } else if (xml.compare(lt, 2, "</") == 0) {
      i = skipPast(lt + 2, lt, ">");
      depth = std::max(0, depth - 1);
    } else {
      std::size_t k = lt + 1;
      char quote = 0;
      for (; k < xml.size(); ++k) {
        if (quote != 0) {
          if (xml[k] == quote) quote = 0;
        } else if (xml[k] == '"' || xml[k] == '\'') {
          quote = xml[k];
        } else if (xml[k] == '>') {
          break;
        }
      }
      if (k >= xml.size()) {
        fail(lt, "unterminated tag");
      }
      if (xml[k - 1] != '/' && ++depth > limits.max_depth) {
        fail(lt, "XML elements nested deeper than " + std::to_string(limits.max_depth) +
                     " levels (a URDF needs about 6)");
      }
      i = k + 1;
    }
  }
}

// Joint order and capsule renaming from the XML elements; returns the text urdfdom gets.
std::string readElements(const std::string& xml, const std::string& source,
                         std::vector<std::string>& joint_order) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());  // as urdfdom parses it
  if (doc.Error()) {
    throw Error(source + ": line " + std::to_string(std::max(1, doc.ErrorRow())) + ", column " +
                std::to_string(std::max(1, doc.ErrorCol())) + ": invalid URDF (malformed XML): " +
                doc.ErrorDesc());
  }
  TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    throw Error(source + ": invalid URDF: the root element must be <robot>" +
                (robot ? " (line " + std::to_string(robot->Row()) + " has <" + cut(robot->ValueStr()) +
                             ">)"
                       : std::string()));
  }
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const char* name = joint->Attribute("name");
    if (name != nullptr) {
      joint_order.emplace_back(name);
    }
  }
  // urdfdom 3.0 does not know <capsule>: the robot model only needs the link tree, so a capsule
  // is passed on as a cylinder of the same radius and length (walk::sim reads capsules itself).
  bool renamed = false;
  for (TiXmlElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    for (TiXmlElement* shape = link->FirstChildElement(); shape != nullptr;
         shape = shape->NextSiblingElement()) {
      if (shape->ValueStr() != "visual" && shape->ValueStr() != "collision") continue;
      for (TiXmlElement* geometry = shape->FirstChildElement("geometry"); geometry != nullptr;
           geometry = geometry->NextSiblingElement("geometry")) {
        for (TiXmlElement* g = geometry->FirstChildElement("capsule"); g != nullptr;
             g = g->NextSiblingElement("capsule")) {
          g->SetValue("cylinder");
          renamed = true;
        }
      }
    }
  }
  if (!renamed) {
    return xml;
  }
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.Str();
}

// urdfdom's links own their child links (shared_ptr) and refer to their parent weakly: a joint
// loop, which urdfdom accepts and checkTree() rejects, is a ring of owners that outlives the
// model. A model that is given up is taken apart first.
void releaseLinks(urdf::ModelInterface& model) {
  for (auto& entry : model.links_) {
    entry.second->child_links.clear();
    entry.second->child_joints.clear();
  }
}

void checkTree(const urdf::ModelInterface& model, const std::string& source) {
  const auto root = model.getRoot();
  if (!root) {
    throw Error(source + ": invalid URDF: no root link");
  }
  // Each reached link with its parent link and joint on the way from the root.
  std::map<std::string, std::pair<std::string, std::string>> reached{{root->name, {"", ""}}};
  std::vector<const urdf::Link*> stack{root.get()};
  while (!stack.empty()) {
    const urdf::Link* link = stack.back();
    stack.pop_back();
    for (std::size_t k = 0; k < link->child_links.size(); ++k) {
      const auto& child = link->child_links[k];
      // urdfdom adds a joint's child link and the joint at the same index.
      const std::string joint = k < link->child_joints.size() ? link->child_joints[k]->name
                                : child->parent_joint        ? child->parent_joint->name
                                                             : std::string();
      const auto [it, first] = reached.emplace(child->name, std::make_pair(link->name, joint));
      if (first) {
        stack.push_back(child.get());
        continue;
      }
      // A link reached twice is the child of two joints (urdfdom keeps both): a loop if it
      // is an ancestor of the link it is reached from again.
      std::vector<std::string> joints{joint};
      for (std::string at = link->name; !at.empty() && at != child->name;
           at = reached.at(at).first) {
        joints.push_back(reached.at(at).second);
      }
      if (joints.back().empty()) {  // the root reached: no loop
        throw Error(source + ": link '" + cut(child->name) + "' is the child of two joints, '" +
                    cut(it->second.second) + "' and '" + cut(joint) +
                    "' (a URDF must be a tree from the root '" + cut(root->name) + "')");
      }
      std::string names;
      for (auto j = joints.rbegin(); j != joints.rend(); ++j) {
        names += (names.empty() ? "'" : ", '") + cut(*j) + "'";
      }
      throw Error(source + ": joint loop through joints " + names + " (link '" +
                  cut(child->name) + "' is its own ancestor; a URDF must be a tree from the root '" +
                  cut(root->name) + "')");
    }
  }
  for (const auto& [name, link] : model.links_) {
    if (reached.count(name) != 0) continue;
    // Follow the parents of a link outside the tree: it ends in a loop (a link that is its own
    // ancestor) or at a second root.
    std::vector<std::string> path;
    std::map<std::string, std::size_t> seen;
    urdf::LinkConstSharedPtr at = link;
    while (at && at->parent_joint && seen.emplace(at->name, path.size()).second) {
      path.push_back(at->parent_joint->name);
      at = model.getLink(at->parent_joint->parent_link_name);
    }
    if (at && seen.count(at->name) != 0 && at->parent_joint) {
      std::string joints;
      for (std::size_t k = seen.at(at->name); k < path.size(); ++k) {
        joints += (joints.empty() ? "'" : ", '") + cut(path[k]) + "'";
      }
      throw Error(source + ": joint loop through joints " + joints + " (link '" + cut(at->name) +
                  "' is its own ancestor; a URDF must be a tree from the root '" + cut(root->name) +
                  "')");
    }
    throw Error(source + ": link '" + cut(name) + "' is not connected to the root link '" +
                cut(root->name) + "'");
  }
}

// A floating joint from an inertia-free root (`world`) to the base: make the base the root.
std::string mapWorldFloatingJoint(urdf::ModelInterface& model) {
  const auto root = model.root_link_;
  const bool massless = !root->inertial || root->inertial->mass == 0.0;
  if (!massless || root->child_joints.size() != 1 ||
      root->child_joints.front()->type != urdf::Joint::FLOATING) {
    return "";
  }
  const urdf::JointSharedPtr joint = root->child_joints.front();
  const urdf::LinkSharedPtr base = root->child_links.front();
  base->parent_joint.reset();
  base->setParent(urdf::LinkSharedPtr());
  root->child_joints.clear();
  root->child_links.clear();
  model.joints_.erase(joint->name);
  model.links_.erase(root->name);
  model.root_link_ = base;
  return joint->name;
}

class RangeCheck {
 public:
  explicit RangeCheck(const std::string& source) : source_(source) {}

  // |v| <= bound (v finite) for `quantity` of `owner` ("link 'x'", "joint 'y'").
  void magnitude(const std::string& owner, const std::string& quantity, double v, double bound,
                 const char* unit) const {
    if (!(std::abs(v) <= bound)) {
      fail(owner, quantity, v, "-" + number(bound) + ", " + number(bound), unit);
    }
  }
  // 0 <= v <= bound.
  void nonNegative(const std::string& owner, const std::string& quantity, double v, double bound,
                   const char* unit) const {
    if (!(v >= 0.0 && v <= bound)) {
      fail(owner, quantity, v, "0, " + number(bound), unit);
    }
  }
  void vector(const std::string& owner, const std::string& quantity, const urdf::Vector3& v,
              double bound) const {
    magnitude(owner, quantity + " x", v.x, bound, "m");
    magnitude(owner, quantity + " y", v.y, bound, "m");
    magnitude(owner, quantity + " z", v.z, bound, "m");
  }
  void pose(const std::string& owner, const std::string& quantity, const urdf::Pose& p) const {
    vector(owner, quantity + " xyz", p.position, kUrdfLimits.max_length);
    const urdf::Rotation& r = p.rotation;
    const double norm = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
    if (!(std::abs(norm - 1.0) < 1e-6)) {
      throw Error(source_ + ": " + owner + ": " + quantity + " rotation is not finite");
    }
  }
  void geometry(const std::string& owner, const std::string& quantity,
                const urdf::GeometrySharedPtr& g) const {
    if (!g) return;
    const double bound = kUrdfLimits.max_length;
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& dim = static_cast<const urdf::Box&>(*g).dim;
        nonNegative(owner, quantity + " box size x", dim.x, bound, "m");
        nonNegative(owner, quantity + " box size y", dim.y, bound, "m");
        nonNegative(owner, quantity + " box size z", dim.z, bound, "m");
        break;
      }
      case urdf::Geometry::SPHERE:
        nonNegative(owner, quantity + " sphere radius", static_cast<const urdf::Sphere&>(*g).radius,
                    bound, "m");
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        nonNegative(owner, quantity + " cylinder radius", c.radius, bound, "m");
        nonNegative(owner, quantity + " cylinder length", c.length, bound, "m");
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& scale = static_cast<const urdf::Mesh&>(*g).scale;
        magnitude(owner, quantity + " mesh scale x", scale.x, bound, "");
        magnitude(owner, quantity + " mesh scale y", scale.y, bound, "");
        magnitude(owner, quantity + " mesh scale z", scale.z, bound, "");
        break;
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& owner, const std::string& quantity, double v,
                         const std::string& range, const char* unit) const {
    const std::string u = *unit != '\0' ? std::string(" ") + unit : std::string();
    throw Error(source_ + ": " + owner + ": " + quantity + " " + number(v) + u +
                " is outside the physical range [" + range + "]" + u);
  }
  const std::string& source_;
};

void checkInertial(const urdf::Link& link, const RangeCheck& range, const std::string& source) {
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  const std::string owner = "link '" + cut(link.name) + "'";
  range.pose(owner, "<inertial> origin", in.origin);
  range.nonNegative(owner, "mass", in.mass, kUrdfLimits.max_mass, "kg");
  const double entries[] = {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
  const char* names[] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  for (int k = 0; k < 6; ++k) {
    range.magnitude(owner, std::string("inertia ") + names[k], entries[k], kUrdfLimits.max_inertia,
                    "kg m^2");
  }
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (in.mass == 0.0) {
    if (!inertia.isZero(0.0)) {
      throw Error(source + ": " + owner +
                  ": mass 0 with a non-zero inertia (a massless link has zero inertia)");
    }
    return;
  }
  // Principal moments I1 <= I2 <= I3: a rigid body has I1 > 0 and I1 + I2 >= I3.
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly).eigenvalues();
  const std::string listed =
      " (principal moments " + number(moments(0)) + ", " + number(moments(1)) + ", " +
      number(moments(2)) + " kg m^2)";
  if (!(moments(0) > 1e-12 * moments(2)) || !(moments(0) > 0.0)) {
    throw Error(source + ": " + owner + ": inertia is not positive definite" + listed);
  }
  // Relative tolerance 1e-4: descriptions exported from CAD print about six significant digits,
  // so a thin plate (I1 + I2 = I3 exactly) comes out up to a few 1e-6 short.
  if (moments(0) + moments(1) < moments(2) * (1.0 - 1e-4)) {
    throw Error(source + ": " + owner +
                ": inertia violates the triangle inequality I1 + I2 >= I3" + listed);
  }
}

void checkRanges(const urdf::ModelInterface& model, const std::string& source) {
  const RangeCheck range(source);
  const UrdfLimits& limits = kUrdfLimits;
  for (const auto& [name, link] : model.links_) {
    checkInertial(*link, range, source);
    const std::string owner = "link '" + cut(name) + "'";
    for (const auto& visual : link->visual_array) {
      if (!visual) continue;
      range.pose(owner, "<visual> origin", visual->origin);
      range.geometry(owner, "visual shape", visual->geometry);
    }
    for (const auto& collision : link->collision_array) {
      if (!collision) continue;
      range.pose(owner, "<collision> origin", collision->origin);
      range.geometry(owner, "collision shape", collision->geometry);
    }
  }
  for (const auto& [name, joint] : model.joints_) {
    const std::string owner = "joint '" + cut(name) + "'";
    if (joint->mimic) {
      throw Error(source + ": " + owner + ": <mimic> of joint '" + cut(joint->mimic->joint_name) +
                  "' is not supported (walk would treat it as an independent joint): make the "
                  "joint independent by removing <mimic>, or fixed");
    }
    range.pose(owner, "origin", joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) continue;
    const urdf::Vector3& a = joint->axis;
    range.magnitude(owner, "axis x", a.x, limits.max_length, "");
    range.magnitude(owner, "axis y", a.y, limits.max_length, "");
    range.magnitude(owner, "axis z", a.z, limits.max_length, "");
    if (joint->limits) {
      const bool prismatic = joint->type == urdf::Joint::PRISMATIC;
      const double position = prismatic ? limits.max_length : limits.max_position;
      const char* unit = prismatic ? "m" : "rad";
      range.magnitude(owner, "lower limit", joint->limits->lower, position, unit);
      range.magnitude(owner, "upper limit", joint->limits->upper, position, unit);
      range.nonNegative(owner, "effort limit", joint->limits->effort, limits.max_effort,
                        prismatic ? "N" : "N m");
      range.nonNegative(owner, "velocity limit", joint->limits->velocity, limits.max_velocity,
                        prismatic ? "m/s" : "rad/s");
    }
    if (joint->dynamics) {
      range.nonNegative(owner, "damping", joint->dynamics->damping, limits.max_damping, "");
      range.nonNegative(owner, "friction", joint->dynamics->friction, limits.max_damping, "");
    }
  }
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    throw Error(path + ": cannot open file");
  }
  const std::streamoff size = in.tellg();
  if (size > static_cast<std::streamoff>(kUrdfLimits.max_bytes)) {
    throw Error(path + ": file of " + std::to_string(size) + " bytes is larger than the limit of " +
                std::to_string(kUrdfLimits.max_bytes) + " bytes");
  }
  in.seekg(0);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw Error(path + ": read error");
  }
  return text.str();
}

UrdfDocument parseUrdfDocument(const std::string& xml, const std::string& source) {
  checkTextShape(xml, source);
  UrdfDocument doc;
  std::vector<std::string> element_order;
  const std::string text = readElements(xml, source, element_order);

  CapturingOutputHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  {
    // console_bridge's handler is process-wide: hold it only for the parse.
    std::lock_guard<std::mutex> lock(consoleMutex());
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      handler.messages += std::string(handler.messages.empty() ? "" : "; ") + e.what();
      handler.errors = true;
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model || handler.errors) {
    if (model) releaseLinks(*model);
    throw Error(source + ": invalid URDF: " +
                (handler.messages.empty() ? std::string("urdfdom rejected the document")
                                          : handler.messages));
  }
  try {
    checkTree(*model, source);
    doc.world_joint = mapWorldFloatingJoint(*model);
    checkRanges(*model, source);
  } catch (...) {
    releaseLinks(*model);  // a rejected joint loop would leak its links
    throw;
  }

  std::set<std::string> listed;
  for (const std::string& name : element_order) {
    const auto it = model->joints_.find(name);
    if (it == model->joints_.end() || !listed.insert(name).second) {
      continue;  // the mapped world joint, or a repeated name (urdfdom keeps the last)
    }
    doc.joint_elements.push_back(name);
    if (it->second->type != urdf::Joint::FIXED) {
      doc.joint_order.push_back(name);
    }
  }
  doc.model = model;
  return doc;
}

std::shared_ptr<urdf::ModelInterface> parseUrdf(const std::string& xml, const std::string& source) {
  return parseUrdfDocument(xml, source).model;
}

}  // namespace walk
