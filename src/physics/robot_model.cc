#include "physics/robot_model.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>

namespace wearlab::physics {
namespace {

// where a message points: the URDF file and a line in it
struct Where {
  const std::string& file;
  int line;
};

[[noreturn]] void fail(const Where& at, const std::string& what) {
  throw std::invalid_argument(at.file + ":" + std::to_string(at.line) + ": " + what);
}

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// whitespace-separated numbers of an attribute; false when any is not a number
bool parse_numbers(const char* text, std::vector<double>& values) {
  values.clear();
  const char* p = text;
  const char* end = text + std::char_traits<char>::length(text);
  while (true) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p == end) break;
    double value = 0.0;
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || (next < end && !std::isspace(static_cast<unsigned char>(*next)))) {
      return false;
    }
    values.push_back(value);
    p = next;
  }
  return true;
}

// whether an attribute must be given
enum class Presence { kRequired, kOptional };

// checks that attribute `name` of `element` holds `count` numbers; a missing attribute is an
// error when it is required
void check_numbers(const Where& file, const TiXmlElement& element, const char* name,
                   std::size_t count, Presence presence, const std::string& owner) {
  const char* text = element.Attribute(name);
  const Where at{file.file, element.Row()};
  if (text == nullptr) {
    if (presence == Presence::kRequired) {
      fail(at, owner + ": <" + element.ValueStr() + "> has no '" + name + "' attribute; expected " +
                   std::to_string(count) + (count == 1 ? " number" : " numbers"));
    }
    return;
  }
  std::vector<double> values;
  if (!parse_numbers(text, values) || values.size() != count) {
    fail(at, owner + ": <" + element.ValueStr() + " " + name + "=\"" + text + "\">; expected " +
                 std::to_string(count) + (count == 1 ? " number" : " numbers"));
  }
  for (double v : values) {
    if (!std::isfinite(v)) {
      fail(at, owner + ": <" + element.ValueStr() + " " + name + "=\"" + text +
                   "\">; expected finite numbers");
    }
  }
}

void check_origin(const Where& file, const TiXmlElement& parent, const std::string& owner) {
  if (const TiXmlElement* origin = parent.FirstChildElement("origin")) {
    check_numbers(file, *origin, "xyz", 3, Presence::kOptional, owner);
    check_numbers(file, *origin, "rpy", 3, Presence::kOptional, owner);
  }
}

// a <visual> or <collision> element: exactly one known shape with its attributes
void check_geometry_element(const Where& file, const TiXmlElement& element,
                            const std::string& owner) {
  check_origin(file, element, owner);
  const TiXmlElement* geometry = element.FirstChildElement("geometry");
  const Where at{file.file, element.Row()};
  if (geometry == nullptr) {
    fail(at, owner + ": <" + element.ValueStr() +
                 "> has no <geometry>; expected one of sphere, box, cylinder, mesh");
  }
  const TiXmlElement* shape = geometry->FirstChildElement();
  if (shape == nullptr || shape->NextSiblingElement() != nullptr) {
    fail({file.file, geometry->Row()},
         owner + ": <geometry> must hold exactly one of sphere, box, cylinder, mesh");
  }
  const std::string& kind = shape->ValueStr();
  if (kind == "sphere") {
    check_numbers(file, *shape, "radius", 1, Presence::kRequired, owner);
  } else if (kind == "box") {
    check_numbers(file, *shape, "size", 3, Presence::kRequired, owner);
  } else if (kind == "cylinder") {
    check_numbers(file, *shape, "radius", 1, Presence::kRequired, owner);
    check_numbers(file, *shape, "length", 1, Presence::kRequired, owner);
  } else if (kind == "mesh") {
    if (shape->Attribute("filename") == nullptr) {
      fail({file.file, shape->Row()}, owner + ": <mesh> has no 'filename' attribute");
    }
    check_numbers(file, *shape, "scale", 3, Presence::kOptional, owner);
  } else {
    fail({file.file, shape->Row()},
         owner + ": unknown geometry <" + kind + ">; expected one of sphere, box, cylinder, mesh");
  }
}

// what the XML pass records for the model: document order, lines, the contact extension
struct XmlLink {
  std::string name;
  int line = 0;
  std::vector<int> visual_lines;
  std::vector<int> collision_lines;
  std::optional<double> lateral_friction;
};
struct XmlJoint {
  std::string name;
  int line = 0;
  int limit_line = 0;
};
struct XmlRobot {
  std::vector<XmlLink> links;
  std::vector<XmlJoint> joints;
};

// the document's <robot> element; `doc` holds the parsed file
const TiXmlElement& parse_robot_element(const std::string& file, const std::string& text,
                                        TiXmlDocument& doc) {
  const Where top{file, 1};
  doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    fail({file, doc.ErrorRow()},
         std::string("XML error: ") + doc.ErrorDesc() + "; expected a well-formed URDF file");
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    fail(top, "the root element is not <robot>; expected a URDF file");
  }
  if (robot->Attribute("name") == nullptr) {
    fail({file, robot->Row()}, "<robot> has no 'name' attribute");
  }
  return *robot;
}

// a link's <inertial>: a mass value and six inertia numbers
void check_inertial_element(const std::string& file, const TiXmlElement& inertial,
                            const std::string& owner) {
  check_origin({file, 0}, inertial, owner);
  const TiXmlElement* mass = inertial.FirstChildElement("mass");
  if (mass == nullptr) {
    fail({file, inertial.Row()}, owner +
                                     ": <inertial> has no <mass>; expected "
                                     "<mass value=\"...\"/> [kg]");
  }
  check_numbers({file, 0}, *mass, "value", 1, Presence::kRequired, owner);
  const TiXmlElement* inertia = inertial.FirstChildElement("inertia");
  if (inertia == nullptr) {
    fail({file, inertial.Row()},
         owner + ": <inertial> has no <inertia>; expected ixx ixy ixz iyy iyz izz [kg m^2]");
  }
  for (const char* key : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
    check_numbers({file, 0}, *inertia, key, 1, Presence::kRequired, owner);
  }
}

// Bullet's contact extension of a link: <contact><lateral_friction value="mu"/></contact>
std::optional<double> read_lateral_friction(const std::string& file, const TiXmlElement& link,
                                            const std::string& owner) {
  const TiXmlElement* contact = link.FirstChildElement("contact");
  if (contact == nullptr) return std::nullopt;
  const TiXmlElement* friction = contact->FirstChildElement("lateral_friction");
  if (friction == nullptr) return std::nullopt;
  check_numbers({file, 0}, *friction, "value", 1, Presence::kRequired, owner);
  const double mu = std::stod(friction->Attribute("value"));
  if (mu < 0.0) {
    fail({file, friction->Row()},
         owner + ": <lateral_friction value=\"" + format_number(mu) + "\">; expected >= 0");
  }
  return mu;
}

// one <link>: a unique name, its inertial, visual and collision elements, its friction
XmlLink check_link_element(const std::string& file, const TiXmlElement& link,
                           std::set<std::string>& link_names) {
  const char* name = link.Attribute("name");
  if (name == nullptr) fail({file, link.Row()}, "<link> has no 'name' attribute");
  const std::string owner = std::string("link '") + name + "'";
  if (!link_names.insert(name).second) {
    fail({file, link.Row()}, owner + " is defined twice; expected unique link names");
  }
  XmlLink record{name, link.Row(), {}, {}, std::nullopt};
  if (const TiXmlElement* inertial = link.FirstChildElement("inertial")) {
    check_inertial_element(file, *inertial, owner);
  }
  for (const TiXmlElement* visual = link.FirstChildElement("visual"); visual != nullptr;
       visual = visual->NextSiblingElement("visual")) {
    check_geometry_element({file, 0}, *visual, owner);
    record.visual_lines.push_back(visual->Row());
  }
  for (const TiXmlElement* collision = link.FirstChildElement("collision"); collision != nullptr;
       collision = collision->NextSiblingElement("collision")) {
    check_geometry_element({file, 0}, *collision, owner);
    record.collision_lines.push_back(collision->Row());
  }
  record.lateral_friction = read_lateral_friction(file, link, owner);
  return record;
}

// a joint's type attribute: one of the supported types
std::string check_joint_type(const Where& at, const TiXmlElement& joint, const std::string& owner) {
  const char* type = joint.Attribute("type");
  if (type == nullptr) {
    fail(at, owner +
                 " has no 'type' attribute; expected revolute, continuous, prismatic or "
                 "fixed");
  }
  const std::string type_name = type;
  if (type_name != "revolute" && type_name != "continuous" && type_name != "prismatic" &&
      type_name != "fixed") {
    fail(at, owner + ": type '" + type_name +
                 "' is not supported; expected revolute, continuous, prismatic or fixed");
  }
  return type_name;
}

// a joint's <parent> and <child>: defined links, each link the child of one joint at most
void check_joint_links(const std::string& file, const Where& at, const TiXmlElement& joint,
                       const std::string& owner, const std::set<std::string>& link_names,
                       std::set<std::string>& children) {
  for (const char* role : {"parent", "child"}) {
    const TiXmlElement* element = joint.FirstChildElement(role);
    const char* link = element != nullptr ? element->Attribute("link") : nullptr;
    if (link == nullptr) {
      fail(at, owner + " has no <" + role + " link=\"...\"/>; expected the name of a link");
    }
    if (link_names.count(link) == 0) {
      fail({file, element->Row()}, owner + ": " + role + " link '" + link +
                                       "' is not defined; expected one of the <link> names");
    }
    if (std::string(role) == "child" && !children.insert(link).second) {
      fail({file, element->Row()}, owner + ": link '" + link +
                                       "' is already the child of another joint; expected a "
                                       "tree");
    }
  }
}

// a joint's <limit> (required for revolute and prismatic joints) and <dynamics>; returns the
// limit's line, 0 when there is none
int check_joint_limits(const std::string& file, const Where& at, const TiXmlElement& joint,
                       const std::string& owner, const std::string& type_name) {
  const TiXmlElement* limit = joint.FirstChildElement("limit");
  if (limit == nullptr && (type_name == "revolute" || type_name == "prismatic")) {
    fail(at, owner + " (" + type_name +
                 ") has no <limit>; expected <limit lower upper effort velocity/>");
  }
  int limit_line = 0;
  if (limit != nullptr) {
    limit_line = limit->Row();
    check_numbers({file, 0}, *limit, "lower", 1, Presence::kOptional, owner);
    check_numbers({file, 0}, *limit, "upper", 1, Presence::kOptional, owner);
    check_numbers({file, 0}, *limit, "effort", 1, Presence::kRequired, owner);
    check_numbers({file, 0}, *limit, "velocity", 1, Presence::kRequired, owner);
  }
  if (const TiXmlElement* dynamics = joint.FirstChildElement("dynamics")) {
    check_numbers({file, 0}, *dynamics, "damping", 1, Presence::kOptional, owner);
    check_numbers({file, 0}, *dynamics, "friction", 1, Presence::kOptional, owner);
  }
  return limit_line;
}

// one <joint>: a unique name, a supported type, its links, origin, axis, limits and dynamics
XmlJoint check_joint_element(const std::string& file, const TiXmlElement& joint,
                             const std::set<std::string>& link_names,
                             std::set<std::string>& joint_names, std::set<std::string>& children) {
  const Where at{file, joint.Row()};
  const char* name = joint.Attribute("name");
  if (name == nullptr) fail(at, "<joint> has no 'name' attribute");
  const std::string owner = std::string("joint '") + name + "'";
  if (!joint_names.insert(name).second) {
    fail(at, owner + " is defined twice; expected unique joint names");
  }
  const std::string type_name = check_joint_type(at, joint, owner);
  check_joint_links(file, at, joint, owner, link_names, children);
  check_origin({file, 0}, joint, owner);
  if (const TiXmlElement* axis = joint.FirstChildElement("axis")) {
    check_numbers({file, 0}, *axis, "xyz", 3, Presence::kOptional, owner);
  }
  XmlJoint record{name, joint.Row(), 0};
  record.limit_line = check_joint_limits(file, at, joint, owner, type_name);
  return record;
}

// structural checks urdfdom would otherwise report only through its console log
XmlRobot check_xml(const std::string& file, const std::string& text) {
  TiXmlDocument doc;
  const TiXmlElement& robot = parse_robot_element(file, text, doc);
  XmlRobot out;
  std::set<std::string> link_names;
  for (const TiXmlElement* link = robot.FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    out.links.push_back(check_link_element(file, *link, link_names));
  }
  if (out.links.empty()) fail({file, robot.Row()}, "<robot> has no <link>");
  std::set<std::string> joint_names;
  std::set<std::string> children;
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    out.joints.push_back(check_joint_element(file, *joint, link_names, joint_names, children));
  }
  if (children.size() + 1 != out.links.size()) {
    fail({file, robot.Row()}, std::to_string(out.links.size() - children.size()) +
                                  " links are no joint's child; expected exactly one root link");
  }
  return out;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  out.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return out;
}

// mesh file name in the URDF -> file on disk
std::filesystem::path resolve_mesh_path(const std::filesystem::path& urdf,
                                        const std::string& filename,
                                        const std::vector<std::filesystem::path>& package_paths) {
  namespace fs = std::filesystem;
  const fs::path folder = urdf.parent_path();
  constexpr std::string_view kFile = "file://";
  constexpr std::string_view kPackage = "package://";
  if (filename.rfind(kFile, 0) == 0) return fs::path(filename.substr(kFile.size()));
  if (filename.rfind(kPackage, 0) != 0) {
    const fs::path path(filename);
    return path.is_absolute() ? path : folder / path;
  }
  const std::string rest_text = filename.substr(kPackage.size());
  const std::size_t slash = rest_text.find('/');
  const std::string package = rest_text.substr(0, slash);
  const fs::path rest =
      slash == std::string::npos ? fs::path() : fs::path(rest_text.substr(slash + 1));
  std::vector<fs::path> candidates;
  for (const fs::path& dir : package_paths) {
    if (dir.filename() == package) candidates.push_back(dir / rest);
    candidates.push_back(dir / package / rest);
  }
  for (fs::path dir = fs::absolute(folder); !dir.empty(); dir = dir.parent_path()) {
    if (dir.filename() == package) candidates.push_back(dir / rest);
    candidates.push_back(dir / package / rest);
    if (dir == dir.parent_path()) break;
  }
  candidates.push_back(folder / rest);
  candidates.push_back(folder.parent_path() / rest);
  std::error_code ec;
  for (const fs::path& candidate : candidates) {
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return folder / rest;
}

// which of a link's lists a geometry belongs to
enum class GeometryRole { kVisual, kCollision };

// a URDF <visual>/<collision> geometry as a Geometry, meshes loaded
Geometry make_geometry(const urdf::Geometry& source, const urdf::Pose& origin,
                       GeometryRole geometry_role, const std::filesystem::path& urdf,
                       const Where& at, const std::string& owner, const LoadOptions& options,
                       std::vector<std::string>& warnings) {
  const bool collision = geometry_role == GeometryRole::kCollision;
  const std::string role = collision ? "<collision>" : "<visual>";
  Geometry out;
  out.origin = to_isometry(origin);
  auto require_positive = [&](double value, const std::string& what) {
    if (!(value > 0.0)) {
      fail(at,
           owner + ": " + role + " " + what + " is " + format_number(value) + "; expected > 0 m");
    }
  };
  switch (source.type) {
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(source);
      out.type = GeometryType::kSphere;
      out.radius_m = sphere.radius;
      require_positive(sphere.radius, "sphere radius");
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(source);
      out.type = GeometryType::kBox;
      out.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      for (int i = 0; i < 3; ++i) require_positive(out.box_size_m[i], "box size");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(source);
      out.type = GeometryType::kCylinder;
      out.radius_m = cylinder.radius;
      out.length_m = cylinder.length;
      require_positive(cylinder.radius, "cylinder radius");
      require_positive(cylinder.length, "cylinder length");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(source);
      out.type = GeometryType::kMesh;
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if (!(scale.minCoeff() > 0.0)) {
        fail(at, owner + ": " + role + " mesh '" + mesh.filename +
                     "' has a scale component <= 0; expected positive scale factors");
      }
      out.mesh_file = resolve_mesh_path(urdf, mesh.filename, options.package_paths);
      if (!collision && !options.load_visual_meshes) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(out.mesh_file, ec)) {
          warnings.push_back(at.file + ":" + std::to_string(at.line) + ": " + owner +
                             ": <visual> mesh '" + mesh.filename + "' not found (looked for " +
                             out.mesh_file.string() +
                             "); accepted because visual meshes are not loaded");
        }
        break;
      }
      try {
        out.mesh = load_mesh(out.mesh_file, scale);
      } catch (const std::invalid_argument& error) {
        fail(at, owner + ": " + role + " mesh '" + mesh.filename + "': " + error.what());
      }
      if (collision) {
        out.hull_vertices_m = convex_hull_vertices(out.mesh.vertices_m);
        if (out.hull_vertices_m.empty()) {
          fail(at, owner + ": <collision> mesh '" + mesh.filename +
                       "' spans no volume; expected a solid for its convex hull");
        }
        out.exact_hull_vertex_count = static_cast<int>(out.hull_vertices_m.size());
        out.hull_vertices_m = simplify_hull(out.hull_vertices_m, options.hull_vertex_budget);
      }
      break;
    }
  }
  return out;
}

// what is wrong with an inertia tensor, or "" when it is positive definite and physically
// realisable (each principal moment <= the sum of the others, relative tolerance 1e-9)
std::string inertia_problem(const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  const Eigen::Vector3d moments = solver.eigenvalues();
  const std::string listed = format_number(moments[0]) + ", " + format_number(moments[1]) + ", " +
                             format_number(moments[2]);
  if (!(moments.minCoeff() > 0.0)) {
    return "the inertia tensor is not positive definite (principal moments " + listed +
           " kg m^2); expected all > 0";
  }
  const double tolerance = 1e-9 * moments.sum();
  for (int i = 0; i < 3; ++i) {
    if (moments[i] > moments.sum() - moments[i] + tolerance) {
      return "the inertia tensor's principal moments " + listed +
             " kg m^2 violate the triangle inequality; expected each <= the sum of the other two";
    }
  }
  return "";
}

// mass, centre of mass and inertia of a link from urdfdom; the tensor is checked on the
// merged body, so its problem is returned rather than thrown
std::string fill_inertial(const urdf::Link& source, const std::string& file, int line, Link& link) {
  if (!source.inertial) return "";
  const Where at{file, line};
  const std::string owner = "link '" + link.name + "'";
  const urdf::Inertial& inertial = *source.inertial;
  if (!(inertial.mass >= 0.0)) {
    fail(at, owner + ": <mass value=\"" + format_number(inertial.mass) + "\">; expected >= 0 kg");
  }
  link.mass_kg = inertial.mass;
  const Eigen::Isometry3d frame = to_isometry(inertial.origin);
  link.com_m = frame.translation();
  Eigen::Matrix3d inertia;
  inertia << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz,
      inertial.ixz, inertial.iyz, inertial.izz;
  link.inertia_kg_m2 = frame.linear() * inertia * frame.linear().transpose();
  if (link.mass_kg == 0.0 && inertia.isZero(0.0)) return "";
  return inertia_problem(inertia);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(path.string() + ": cannot open the URDF file");
  }
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

}  // namespace

int RobotModel::find_link(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::link_index(std::string_view name) const {
  const int index = find_link(name);
  if (index < 0) {
    throw std::invalid_argument(source_file_.string() + ": no link named '" + std::string(name) +
                                "'");
  }
  return index;
}

int RobotModel::joint_index(std::string_view name) const {
  const int index = find_joint(name);
  if (index < 0) {
    throw std::invalid_argument(source_file_.string() + ": no joint named '" + std::string(name) +
                                "'");
  }
  return index;
}

int RobotModel::actuated_index(std::string_view name) const {
  const Joint& joint = joints_[joint_index(name)];
  if (joint.actuated_index < 0) {
    throw std::invalid_argument(source_file_.string() + ": joint '" + std::string(name) +
                                "' is fixed; expected a revolute, continuous or prismatic joint");
  }
  return joint.actuated_index;
}

std::vector<std::filesystem::path> split_package_path(std::string_view list) {
  std::vector<std::filesystem::path> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t colon = std::min(list.find(':', start), list.size());
    if (colon > start) out.emplace_back(std::string(list.substr(start, colon - start)));
    start = colon + 1;
  }
  return out;
}

namespace {

// the load options' ranges
void check_load_options(const std::string& file, const LoadOptions& options) {
  if (options.hull_vertex_budget < 0 ||
      (options.hull_vertex_budget > 0 && options.hull_vertex_budget < 42)) {
    throw std::invalid_argument(
        file + ": load option hull_vertex_budget = " + std::to_string(options.hull_vertex_budget) +
        "; expected 0 (no simplification) or at least 42");
  }
  if (!(options.placeholder_mass_fraction >= 0.0 && options.placeholder_mass_fraction < 1.0)) {
    throw std::invalid_argument(file + ": load option placeholder_mass_fraction = " +
                                format_number(options.placeholder_mass_fraction) +
                                "; expected in [0, 1)");
  }
}

// urdfdom's model of the checked text
urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& file, const std::string& text) {
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(text);
  if (!parsed) {
    throw std::invalid_argument(file +
                                ": urdfdom rejected the file (its message is on stderr); "
                                "expected a valid URDF");
  }
  return parsed;
}

// the links in document order, with what is wrong with each one's own inertia tensor
struct LinkTable {
  std::vector<Link> links;
  std::map<std::string, int> index_of;        // link name -> index in `links`
  std::vector<std::string> inertia_problems;  // per link, "" when its tensor is valid
  double total_mass_kg = 0.0;                 // before any placeholder repair
};

LinkTable read_links(const XmlRobot& xml, const urdf::ModelInterface& parsed,
                     const std::filesystem::path& urdf, const LoadOptions& options,
                     std::vector<std::string>& warnings) {
  const std::string file = urdf.string();
  LinkTable table;
  for (const XmlLink& record : xml.links) {
    const urdf::LinkConstSharedPtr source = parsed.getLink(record.name);
    Link link;
    link.name = record.name;
    link.line = record.line;
    link.lateral_friction = record.lateral_friction;
    table.inertia_problems.push_back(fill_inertial(*source, file, record.line, link));
    const std::string owner = "link '" + link.name + "'";
    for (std::size_t i = 0; i < source->collision_array.size(); ++i) {
      const urdf::Collision& collision = *source->collision_array[i];
      link.collisions.push_back(
          make_geometry(*collision.geometry, collision.origin, GeometryRole::kCollision, urdf,
                        {file, record.collision_lines.at(i)}, owner, options, warnings));
    }
    for (std::size_t i = 0; i < source->visual_array.size(); ++i) {
      const urdf::Visual& visual = *source->visual_array[i];
      link.visuals.push_back(make_geometry(*visual.geometry, visual.origin, GeometryRole::kVisual,
                                           urdf, {file, record.visual_lines.at(i)}, owner, options,
                                           warnings));
    }
    table.index_of[link.name] = static_cast<int>(table.links.size());
    table.total_mass_kg += link.mass_kg;
    table.links.push_back(std::move(link));
  }
  return table;
}

JointType joint_type_of(const urdf::Joint& source) {
  switch (source.type) {
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    default:
      return JointType::kFixed;
  }
}

// a joint's limits from urdfdom, checked: lower <= upper, velocity and effort > 0
void read_joint_limits(const urdf::JointLimits& limits, const Where& limit_at,
                       const std::string& owner, Joint& joint) {
  if (joint.type != JointType::kContinuous) {
    if (!(limits.lower <= limits.upper)) {
      fail(limit_at, owner + ": <limit lower=\"" + format_number(limits.lower) + "\" upper=\"" +
                         format_number(limits.upper) + "\">; expected lower <= upper");
    }
    joint.lower = limits.lower;
    joint.upper = limits.upper;
  }
  if (!(limits.velocity > 0.0)) {
    fail(limit_at,
         owner + ": <limit velocity=\"" + format_number(limits.velocity) + "\">; expected > 0");
  }
  if (!(limits.effort > 0.0)) {
    fail(limit_at,
         owner + ": <limit effort=\"" + format_number(limits.effort) + "\">; expected > 0");
  }
  joint.velocity_limit = limits.velocity;
  joint.effort_limit = limits.effort;
}

// one joint from urdfdom, checked; what is accepted but questionable goes to `warnings`
Joint read_joint(const urdf::Joint& source, const XmlJoint& record, const std::string& file,
                 const std::map<std::string, int>& link_of, std::vector<std::string>& warnings) {
  const Where at{file, record.line};
  const std::string owner = "joint '" + record.name + "'";
  Joint joint;
  joint.name = record.name;
  joint.line = record.line;
  joint.parent_link = link_of.at(source.parent_link_name);
  joint.child_link = link_of.at(source.child_link_name);
  joint.origin = to_isometry(source.parent_to_joint_origin_transform);
  joint.type = joint_type_of(source);
  if (joint.type != JointType::kFixed) {
    const Eigen::Vector3d axis(source.axis.x, source.axis.y, source.axis.z);
    if (!(axis.norm() > 1e-12)) {
      fail(at, owner + ": <axis xyz> is the zero vector; expected a direction");
    }
    joint.axis = axis.normalized();
  }
  if (source.dynamics) {
    joint.damping = source.dynamics->damping;
    joint.friction = source.dynamics->friction;
  }
  if (source.limits && joint.type != JointType::kFixed) {
    read_joint_limits(*source.limits, {file, record.limit_line}, owner, joint);
  }
  if (joint.type == JointType::kContinuous) {
    warnings.push_back(file + ":" + std::to_string(record.line) + ": " + owner +
                       " is continuous: no position limits");
  }
  if (joint.type != JointType::kFixed && !source.limits) {
    warnings.push_back(file + ":" + std::to_string(record.line) + ": " + owner +
                       " has no <limit>: no effort or velocity limit");
  }
  return joint;
}

// the joints in document order, and which of them move; links learn their joints
struct JointTable {
  std::vector<Joint> joints;
  std::vector<int> actuated;  // indices into `joints` of the movable joints
};

JointTable read_joints(const XmlRobot& xml, const urdf::ModelInterface& parsed,
                       const std::string& file, const std::map<std::string, int>& link_of,
                       std::vector<Link>& links, std::vector<std::string>& warnings) {
  JointTable table;
  for (const XmlJoint& record : xml.joints) {
    Joint joint = read_joint(*parsed.getJoint(record.name), record, file, link_of, warnings);
    if (joint.type != JointType::kFixed) {
      joint.actuated_index = static_cast<int>(table.actuated.size());
      table.actuated.push_back(static_cast<int>(table.joints.size()));
    }
    const int index = static_cast<int>(table.joints.size());
    links[joint.parent_link].child_joints.push_back(index);
    links[joint.child_link].parent_joint = index;
    table.joints.push_back(std::move(joint));
  }
  return table;
}

// merges fixed joints: depth-first from the root, children in document order; sets each
// link's body and pose in it, and returns the bodies (base first)
std::vector<RigidBody> merge_fixed_joints(int root_link, std::vector<Link>& links,
                                          const std::vector<Joint>& joints) {
  struct Visit {
    int link;
    int body;
    Eigen::Isometry3d pose_in_body;
  };
  std::vector<RigidBody> bodies;
  std::vector<Visit> stack{{root_link, 0, Eigen::Isometry3d::Identity()}};
  bodies.push_back(RigidBody{});
  bodies[0].head_link = root_link;
  while (!stack.empty()) {
    Visit visit = stack.back();
    stack.pop_back();
    // a negative body marks the head of a new body, behind joint -1 - body
    if (visit.body < 0) {
      const int joint_index = -1 - visit.body;
      RigidBody body;
      body.head_link = visit.link;
      body.parent_body = links[joints[joint_index].parent_link].body;
      body.joint = joint_index;
      body.joint_in_parent = visit.pose_in_body;
      visit.body = static_cast<int>(bodies.size());
      visit.pose_in_body = Eigen::Isometry3d::Identity();
      bodies.push_back(std::move(body));
    }
    Link& link = links[visit.link];
    link.body = visit.body;
    link.pose_in_body = visit.pose_in_body;
    bodies[visit.body].links.push_back(visit.link);
    // push children in reverse so that they are visited in document order
    for (auto it = link.child_joints.rbegin(); it != link.child_joints.rend(); ++it) {
      const Joint& joint = joints[*it];
      const Eigen::Isometry3d joint_pose = visit.pose_in_body * joint.origin;
      stack.push_back(
          {joint.child_link, joint.type == JointType::kFixed ? visit.body : -1 - *it, joint_pose});
    }
  }
  return bodies;
}

// mass, centre of mass, inertia and friction of one body from its links
void merge_body_inertial(const std::string& file, const std::vector<Link>& links, RigidBody& body) {
  double mass_kg = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  const Link* friction_source = nullptr;
  for (int index : body.links) {
    const Link& link = links[index];
    mass_kg += link.mass_kg;
    moment += link.mass_kg * (link.pose_in_body * link.com_m);
    if (link.lateral_friction) {
      if (friction_source != nullptr &&
          *friction_source->lateral_friction != *link.lateral_friction) {
        fail({file, link.line},
             "link '" + link.name + "' has lateral_friction " +
                 format_number(*link.lateral_friction) + " but is fixed to link '" +
                 friction_source->name + "' with " +
                 format_number(*friction_source->lateral_friction) +
                 "; links joined by fixed joints share one collider, so expected equal values");
      }
      friction_source = &link;
      body.lateral_friction = link.lateral_friction;
    }
  }
  body.mass_kg = mass_kg;
  body.com_m = mass_kg > 0.0 ? Eigen::Vector3d(moment / mass_kg) : Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (int index : body.links) {
    const Link& link = links[index];
    const Eigen::Matrix3d rotation = link.pose_in_body.linear();
    const Eigen::Vector3d offset = link.pose_in_body * link.com_m - body.com_m;
    inertia += rotation * link.inertia_kg_m2 * rotation.transpose() +
               link.mass_kg * (offset.squaredNorm() * Eigen::Matrix3d::Identity() -
                               offset * offset.transpose());
  }
  body.inertia_kg_m2 = 0.5 * (inertia + inertia.transpose());
}

// what the inertia check of the merged bodies needs to know about the robot
struct InertiaCheck {
  const std::string& file;
  const LoadOptions& options;
  bool fixed_base;
  double total_mass_kg;  // before any repair
  const std::vector<Joint>& joints;
  const std::vector<std::string>& link_problems;  // per link, "" when its tensor is valid
};

// checks one merged body's inertia: a valid body accepts its links' invalid tensors (a warning
// each); an invalid or massless moving body is repaired as a placeholder on request (a warning)
// or returns its offender lines, "FILE:LINE: what"
std::vector<std::string> check_body_inertia(const InertiaCheck& check, std::vector<Link>& links,
                                            RigidBody& body, std::vector<std::string>& warnings) {
  const std::string& file = check.file;
  const Link& head = links[body.head_link];
  const bool moves = body.joint >= 0 || !check.fixed_base;
  const std::string body_problem =
      body.mass_kg > 0.0 ? inertia_problem(body.inertia_kg_m2) : std::string();
  const bool massless = moves && !(body.mass_kg > 0.0);
  std::vector<std::string> invalid_links;  // "FILE:LINE: link 'x': problem"
  for (int index : body.links) {
    if (check.link_problems[index].empty()) continue;
    const Link& link = links[index];
    invalid_links.push_back(file + ":" + std::to_string(link.line) + ": link '" + link.name +
                            "': " + check.link_problems[index]);
  }
  const std::string merged =
      body.links.size() > 1 ? " (merged with every link fixed to it)" : std::string();
  if (body_problem.empty() && !massless) {
    for (const std::string& problem : invalid_links) {
      warnings.push_back(problem + "; accepted: the body it is fixed in (head link '" + head.name +
                         "', " + std::to_string(body.links.size()) +
                         " links) has a valid combined inertia");
    }
    return {};
  }
  std::string what;
  if (massless) {
    what = body.joint >= 0
               ? "joint '" + check.joints[body.joint].name + "' moves link '" + head.name +
                     "' whose mass" + merged + " is 0 kg; expected an <inertial> with mass > 0"
               : "root link '" + head.name + "'" + merged +
                     " has mass 0 kg; a floating base needs mass > 0 (or name the root "
                     "'world' to fix it)";
  } else {
    what = "link '" + head.name + "'" + merged + ": " + body_problem;
  }
  const int line = massless && body.joint >= 0 ? check.joints[body.joint].line : head.line;
  const double placeholder_kg = check.options.placeholder_mass_fraction * check.total_mass_kg;
  if (check.options.repair_placeholder_inertia && body.mass_kg < placeholder_kg) {
    const double min_mass_kg = 1e-4 * check.total_mass_kg;
    const double mass_kg = std::max(body.mass_kg, min_mass_kg);
    if (!(body.mass_kg > 0.0)) body.com_m = head.com_m;
    links[body.head_link].mass_kg += mass_kg - body.mass_kg;
    const double moment_kg_m2 =
        std::max(body.inertia_kg_m2.trace() / 3.0, 0.4 * mass_kg * 0.01 * 0.01);
    body.mass_kg = mass_kg;
    body.inertia_kg_m2 = moment_kg_m2 * Eigen::Matrix3d::Identity();
    warnings.push_back(file + ":" + std::to_string(line) + ": " + what +
                       "; repaired as a placeholder (repair_placeholder_inertia): mass " +
                       format_number(mass_kg) + " kg, isotropic inertia " +
                       format_number(moment_kg_m2) + " kg m^2");
    return {};
  }
  std::vector<std::string> offenders{file + ":" + std::to_string(line) + ": " + what};
  if (body.links.size() > 1) {
    for (const std::string& problem : invalid_links) offenders.push_back("  " + problem);
  }
  return offenders;
}

// inertia checked on the merged bodies: every offender at once, in one error
void check_body_inertias(const InertiaCheck& check, std::vector<Link>& links,
                         std::vector<RigidBody>& bodies, std::vector<std::string>& warnings) {
  std::vector<std::string> offenders;
  for (RigidBody& body : bodies) {
    for (std::string& line : check_body_inertia(check, links, body, warnings)) {
      offenders.push_back(std::move(line));
    }
  }
  if (!offenders.empty()) {
    std::string message;
    for (const std::string& line : offenders) message += (message.empty() ? "" : "\n") + line;
    throw std::invalid_argument(message);
  }
}

}  // namespace

RobotModel load_robot_model(const std::filesystem::path& urdf, const LoadOptions& options) {
  const std::string file = urdf.string();
  check_load_options(file, options);
  const std::string text = read_file(urdf);
  const XmlRobot xml = check_xml(file, text);
  const urdf::ModelInterfaceSharedPtr parsed = parse_urdf(file, text);

  RobotModel model;
  model.name_ = parsed->getName();
  model.source_file_ = urdf;
  LinkTable links = read_links(xml, *parsed, urdf, options, model.warnings_);
  model.links_ = std::move(links.links);
  JointTable joints =
      read_joints(xml, *parsed, file, links.index_of, model.links_, model.warnings_);
  model.joints_ = std::move(joints.joints);
  model.actuated_joints_ = std::move(joints.actuated);

  // the root, and whether it is the world
  model.root_link_ = links.index_of.at(parsed->getRoot()->name);
  model.fixed_base_ = model.links_[model.root_link_].name == "world";

  // rigid bodies: fixed joints merged, inertia checked on the merged bodies
  model.bodies_ = merge_fixed_joints(model.root_link_, model.links_, model.joints_);
  for (RigidBody& body : model.bodies_) merge_body_inertial(file, model.links_, body);
  const InertiaCheck check{
      file, options, model.fixed_base_, links.total_mass_kg, model.joints_, links.inertia_problems};
  check_body_inertias(check, model.links_, model.bodies_, model.warnings_);
  model.total_mass_kg_ = 0.0;
  for (const Link& link : model.links_) model.total_mass_kg_ += link.mass_kg;
  return model;
}

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
  }
  return "fixed";
}

}  // namespace wearlab::physics
