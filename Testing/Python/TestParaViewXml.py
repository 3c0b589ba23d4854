"""The ParaView proxies (ParaView/*.xml) match the C++ classes: every proxy's class exists, every
property's command is a method, and each default value, range and enumeration is the C++ one.

usage: TestParaViewXml.py XML...

Needs the Python wrapping (import quadlayout), not ParaView: the defaults are read from freshly
made objects and the ranges checked through the clamping of vtkSetClampMacro.
"""
import sys
import xml.etree.ElementTree as ElementTree

import quadlayout


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def getter(instance, command):
    name = "Get" + command[len("Set"):]
    check(hasattr(instance, name), "%s has %s but no %s" % (instance.GetClassName(), command, name))
    return getattr(instance, name)


def check_property(class_name, element):
    command = element.get("command")
    label = "%s.%s" % (class_name, element.get("name"))
    instance = getattr(quadlayout, class_name)()
    check(hasattr(instance, command), "%s: no method %s" % (label, command))
    if element.tag not in ("IntVectorProperty", "DoubleVectorProperty"):
        return 0
    cast = int if element.tag == "IntVectorProperty" else float
    get = getter(instance, command)
    default = cast(element.get("default_values"))
    check(cast(get()) == default, "%s: XML default %s, C++ default %s" % (label, default, get()))
    checked = 1
    range_domain = element.find("IntRangeDomain")
    if range_domain is None:
        range_domain = element.find("DoubleRangeDomain")
    bounds = {}
    if range_domain is not None:
        bounds = {key: cast(range_domain.get(key)) for key in ("min", "max") if range_domain.get(key)}
    enumeration = element.find("EnumerationDomain")
    if enumeration is not None:
        values = sorted(int(entry.get("value")) for entry in enumeration.findall("Entry"))
        check(values == list(range(values[0], values[-1] + 1)), "%s: gaps in the enum" % label)
        bounds = {"min": values[0], "max": values[-1]}
    if element.find("BooleanDomain") is not None:
        check(default in (0, 1), "%s: boolean default %s" % (label, default))
    set_value = getattr(instance, command)
    step = 1 if cast is int else 1e-3
    # vtkSetClampMacro clamps out-of-range values to the C++ range; it must be the XML one.
    if "min" in bounds:
        set_value(bounds["min"] - step)
        check(cast(get()) == bounds["min"], "%s: XML min %s, C++ clamps to %s"
            % (label, bounds["min"], get()))
        checked += 1
    if "max" in bounds:
        set_value(bounds["max"] + step * max(1.0, abs(bounds["max"])))
        check(cast(get()) == bounds["max"], "%s: XML max %s, C++ clamps to %s"
            % (label, bounds["max"], get()))
        checked += 1
    return checked


def main(paths):
    proxies = checks = 0
    for path in paths:
        for proxy in ElementTree.parse(path).getroot().iter():
            class_name = proxy.get("class")
            if proxy.tag not in ("SourceProxy", "WriterProxy") or not class_name:
                continue
            check(hasattr(quadlayout, class_name), "%s: no class %s" % (path, class_name))
            proxies += 1
            for element in proxy:
                if element.get("command") and element.tag != "InputProperty":
                    checks += check_property(class_name, element)
    check(proxies >= 9, "expected the source, 6 filters, 2 readers and the writer")
    print("%d proxies, %d defaults and bounds agree with the C++ classes" % (proxies, checks))
    print("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
