// The Python module's shared helpers: array arguments checked by name, arrays out, and parameter
// structs bound field by field (keyword constructor with the C++ defaults, repr, validate).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unicycle_control/error.hpp>

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace unicycle_control::python {

namespace py = pybind11;

/// Any array-like of N real numbers as a fixed-size vector (N = Eigen::Dynamic: any 1-D length).
/// A wrong shape is a ValueError, a non-numeric value a TypeError; both name the argument.
template <int N>
Eigen::Matrix<double, N, 1> vector_arg(const py::handle& value, const char* name) {
  py::array array;
  if (py::isinstance<py::array>(value)) {
    array = py::reinterpret_borrow<py::array>(value);
  } else {
    try {
      array = py::module_::import("numpy").attr("asarray")(value);
    } catch (py::error_already_set& e) {  // ragged nesting, or an object NumPy cannot take
      throw py::value_error(
          std::string(name) + " must be " + std::to_string(N) + " real numbers, got " +
          py::str(py::type::of(value)).cast<std::string>() + " (" + e.what() + ")");
    }
  }
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') {
    throw py::type_error(std::string(name) + " must hold real numbers, got dtype " +
                         py::str(array.dtype()).cast<std::string>());
  }
  if (array.ndim() != 1 || (N != Eigen::Dynamic && array.shape(0) != N)) {
    if (N == Eigen::Dynamic) {
      throw py::value_error(std::string(name) + " must be 1-D, got " +
                            std::to_string(array.ndim()) + " dimensions");
    }
    std::string shape = "(";
    for (py::ssize_t i = 0; i < array.ndim(); ++i) {
      shape += (i ? ", " : "") + std::to_string(array.shape(i));
    }
    shape += array.ndim() == 1 ? ",)" : ")";
    throw py::value_error(std::string(name) + " must have shape (" + std::to_string(N) +
                          ",), got " + shape);
  }
  const auto doubles = py::array_t<double, py::array::forcecast>::ensure(array);
  const auto view = doubles.template unchecked<1>();
  Eigen::Matrix<double, N, 1> vector;
  if constexpr (N == Eigen::Dynamic) vector.resize(view.shape(0));
  for (Eigen::Index i = 0; i < vector.size(); ++i) vector[i] = view(i);
  return vector;
}

/// An InvalidParameter with the field's Python path as well: where in the arguments the rejected
/// field is ("PracticalDynamicParams.kinematic.invariant.k1"), for `InvalidParameter.path`.
class InvalidParameterAt : public InvalidParameter {
 public:
  InvalidParameterAt(const InvalidParameter& error, std::string path)
      : InvalidParameter(error), path_(std::move(path)) {}
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

/// The Python paths in @p object (a bound parameter struct named @p prefix, or one reached
/// through its struct-valued properties) of an object of type Struct with the member of the C++
/// field @p field ("Struct::member"): into @p refused the first whose own validate() refuses that
/// field, into @p any the first at all.
inline void find_field(const py::handle& object, const std::string& field,
                       const std::string& prefix, std::string& refused, std::string& any,
                       int depth = 0) {
  const auto split = field.find("::");
  if (!refused.empty() || object.is_none() || split == std::string::npos || depth > 8 ||
      !py::hasattr(object, "_validate_fields")) {
    return;
  }
  const std::string type_name = field.substr(0, split), member = field.substr(split + 2);
  const py::handle type = py::type::handle_of(object);
  if (py::str(type.attr("__name__")).cast<std::string>() == type_name &&
      py::hasattr(object, member.c_str())) {
    if (any.empty()) any = prefix + "." + member;
    try {
      object.attr("_validate_fields")();  // the struct's own validate(), without this search
    } catch (py::error_already_set& e) {
      if (py::hasattr(e.value(), "field") &&
          py::str(e.value().attr("field")).cast<std::string>() == field) {
        refused = prefix + "." + member;
        return;
      }
    }
  }
  const py::handle property = py::module_::import("builtins").attr("property");
  for (const py::handle name : py::reinterpret_steal<py::list>(PyObject_Dir(type.ptr()))) {
    const std::string attribute = py::str(name).cast<std::string>();
    if (attribute.empty() || attribute[0] == '_' || !py::isinstance(type.attr(name), property)) {
      continue;
    }
    find_field(object.attr(name), field, prefix + "." + attribute, refused, any, depth + 1);
  }
}

/// @p call(), with an InvalidParameter it throws given the Python path of its field within
/// @p roots (each named as the caller passed it): where a struct refuses it, else where one has it.
template <typename F>
decltype(auto) naming_path(std::initializer_list<std::pair<py::object, std::string>> roots,
                           F&& call) {
  try {
    return call();
  } catch (const InvalidParameterAt&) {
    throw;
  } catch (const InvalidParameter& e) {
    std::string refused, any;
    for (const auto& [root, name] : roots) find_field(root, e.field(), name, refused, any);
    if (!refused.empty()) throw InvalidParameterAt(e, refused);
    if (!any.empty()) throw InvalidParameterAt(e, any);
    throw;
  }
}

/// A fixed-size vector as a new 1-D float64 array.
template <typename Vector>
py::array_t<double> to_array(const Vector& vector) {
  py::array_t<double> array(static_cast<py::ssize_t>(vector.size()));
  auto view = array.template mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < view.shape(0); ++i) view(i) = vector[static_cast<int>(i)];
  return array;
}

/// One field of a parameter struct: its Python name, member and docstring.
template <typename T, typename M>
struct Field {
  const char* name;
  M T::*member;
  const char* doc;
};

/// A field of T, including one T inherits.
template <typename T, typename M, typename C>
Field<T, M> field(const char* name, M C::*member, const char* doc) {
  return {name, static_cast<M T::*>(member), doc};
}

template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};

/// What a field of type M takes, for error messages: "a float", "an int", "a bool", or "a"
/// and the bound class's name.
template <typename M>
std::string expected_type() {
  if constexpr (std::is_same_v<M, bool>) {
    return "a bool";
  } else if constexpr (std::is_floating_point_v<M>) {
    return "a float";
  } else if constexpr (std::is_integral_v<M>) {
    return "an int";
  } else {
    return "a " + py::str(py::type::of<M>().attr("__name__")).cast<std::string>();
  }
}

/// @p value as the field @p where takes it, or a TypeError naming the field, the type it takes
/// (and @p alternative, e.g. " or None") and the type it got.
template <typename M>
M field_value(const py::object& value, const std::string& where, const char* alternative) {
  try {
    return value.cast<M>();
  } catch (const py::cast_error&) {
    throw py::type_error(where + " must be " + expected_type<M>() + alternative + ", got " +
                         py::str(py::type::of(value).attr("__name__")).cast<std::string>());
  }
}

/// Binds T's fields as attributes, a keyword-only constructor whose defaults are T{}'s (the C++
/// defaults, Table 1's where the paper gives them), a repr that shows every field, equality,
/// copies and pickling by value, and validate().
template <typename T, typename... Ms>
py::class_<T>& def_fields(py::class_<T>& cls, const Field<T, Ms>&... fields) {
  const T defaults{};
  cls.def(py::init([fields...](const Ms&... values) {
            T t;
            ((t.*(fields.member) = values), ...);
            return t;
          }),
          py::kw_only(), py::arg(fields.name) = defaults.*(fields.member)...);
  const auto def_one = [&cls](const auto& f) {
    using Member = std::remove_reference_t<decltype(std::declval<T&>().*(f.member))>;
    if constexpr (IsOptional<Member>::value) {
      // An optional struct reads as the stored struct itself (edits reach the parent), or None.
      using Value = typename Member::value_type;
      const auto member = f.member;
      const std::string where = py::str(cls.attr("__name__")).cast<std::string>() + "." + f.name;
      cls.def_property(
          f.name,
          py::cpp_function(
              [member](T& self) -> Value* { return (self.*member) ? &*(self.*member) : nullptr; },
              py::return_value_policy::reference_internal),
          [member, where](T& self, const py::object& value) {
            if (value.is_none()) {
              self.*member = std::nullopt;
              return;
            }
            self.*member = field_value<Value>(value, where, " or None");
          },
          f.doc);
    } else {
      // A setter that names the field and the type it wants (pybind11's own error lists the
      // overloads of an anonymous function): PracticalKinematicParams.eta_bar must be a float.
      const auto member = f.member;
      const std::string where = py::str(cls.attr("__name__")).cast<std::string>() + "." + f.name;
      cls.def_property(
          f.name,
          py::cpp_function([member](T& self) -> Member& { return self.*member; },
                           py::return_value_policy::reference_internal),
          [member, where](T& self, const py::object& value) {
            self.*member = field_value<Member>(value, where, "");
          },
          f.doc);
    }
  };
  (def_one(fields), ...);
  const std::string type_name = py::str(cls.attr("__name__"));
  cls.def("__repr__", [type_name, fields...](const T& self) {
    std::string text = type_name + "(";
    bool first = true;
    const auto add = [&](const auto& f) {
      text += (first ? "" : ", ") + std::string(f.name) + "=" +
              py::repr(py::cast(self.*(f.member))).template cast<std::string>();
      first = false;
    };
    (add(fields), ...);
    return text + ")";
  });
  cls.def(
      "__eq__",
      [fields...](const T& self, const T& other) {
        return (py::cast(self.*(fields.member)).equal(py::cast(other.*(fields.member))) && ...);
      },
      py::is_operator());
  cls.attr("__hash__") = py::none();  // mutable: equal values, no stable hash
  cls.def("__copy__", [](const T& self) { return T(self); });
  cls.def(
      "__deepcopy__", [](const T& self, const py::dict& /*memo*/) { return T(self); },
      py::arg("memo"));
  // Pickling (multiprocessing sends parameters to workers): the fields in order.
  cls.def(py::pickle(
      [fields...](const T& self) { return py::make_tuple(py::cast(self.*(fields.member))...); },
      [fields...](const py::tuple& state) {
        if (state.size() != sizeof...(Ms))
          throw std::runtime_error("pickled state of the wrong size");
        T t;
        std::size_t i = 0;
        ((t.*(fields.member) = state[i++].template cast<Ms>()), ...);
        return t;
      }));
  cls.def("_validate_fields", [](const T& self) { self.validate(); });
  cls.def(
      "validate",
      [type_name](const T& self) {
        naming_path({{py::cast(self), type_name}}, [&self] { self.validate(); });
      },
      "Raises InvalidParameter (a ValueError) naming the first field out of range.");
  return cls;
}

void bind_parameters(py::module_& m);
void bind_models(py::module_& m);
void bind_controllers(py::module_& m);
void bind_simulation(py::module_& m);

}  // namespace unicycle_control::python
