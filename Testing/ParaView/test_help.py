"""The plugin's help pages: every proxy and property of the XML reaches the GUI's help.

usage: pvpython test_help.py PLUGIN QCH XML...

PLUGIN is the plugin library (QuadLayout.so), QCH the Qt help file the plugin build generated
from the XML (ParaView/paraview_help/QuadLayout.qch), XML the plugin's server-manager files.
Checks that
  - QCH has one page per proxy, named as ParaView's help browser looks it up
    (<group>.<proxy>.html), with the proxy's label and documentation;
  - each page has a row per documented property with its documentation and its default;
  - every property a user can set says its default (the help's Default(s) column shows the raw
    XML value, e.g. 0 for an enumeration) and, when it has a range domain, its range (the help
    does not show ranges);
  - PLUGIN embeds QCH (the GUI's "?" button reads it from the library, not from the file).
Prints "PASSED" at the end.
"""
import base64
import html
import re
import sqlite3
import sys
import xml.etree.ElementTree as ET
import zlib

PROXY_TAGS = ("SourceProxy", "WriterProxy")
PROPERTY_TAGS = ("IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty",
    "InputProperty")


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def words(text):
    """Whitespace-normalised text, as the help's HTML shows it."""
    return " ".join(html.unescape(text or "").split())


def qch_pages(path):
    """{file name: html text} of a Qt compressed help file (SQLite; data is qCompress'ed)."""
    db = sqlite3.connect(path)
    pages = {}
    for name, data in db.execute("SELECT FileNameTable.Name, FileDataTable.Data FROM "
            "FileNameTable JOIN FileDataTable ON FileNameTable.FileId = FileDataTable.Id"):
        if data:  # the table also lists folders, without data
            pages[name] = zlib.decompress(data[4:]).decode("utf-8")  # 4 bytes: its size
    db.close()
    return pages


def property_rows(page):
    """{property name or label: (description, default)} from a proxy page's table."""
    rows = {}
    for name, description, default in re.findall(
            r"<tr>\s*<th>(.*?)</th>\s*<td>(.*?)</td>\s*<td>(.*?)</td>", page, re.S):
        rows[words(name)] = (words(description), words(re.sub(r"<[^>]*>", " ", default)))
    return rows


def stated_default(prop):
    """The phrase the documentation must contain for the property's default, or None."""
    default = prop.get("default_values")
    if default is None:
        return None
    if prop.find("BooleanDomain") is not None:
        return "Default " + ("on" if default.strip() == "1" else "off")
    enum = prop.find("EnumerationDomain")
    if enum is not None:
        texts = [e.get("text") for e in enum.findall("Entry") if e.get("value") == default]
        check(texts, "%s: default %s is not an entry" % (prop.get("name"), default))
        return "Default " + texts[0]
    return "Default " + default


def stated_range(prop):
    """The phrase the documentation must contain for the property's range, or None."""
    for tag in ("IntRangeDomain", "DoubleRangeDomain"):
        domain = prop.find(tag)
        if domain is not None:
            low, high = domain.get("min"), domain.get("max")
            if low is not None and high is not None:
                return "%s to %s" % (low, high)
            if low is not None:
                return "%s or more" % low
    return None


def check_proxy(group, proxy, pages):
    name = proxy.get("name")
    where = "%s.%s" % (group, name)
    page = pages.get(where + ".html")
    check(page is not None, "%s: no help page %s.html in the .qch" % (where, where))
    label = proxy.get("label") or name
    check("<title>%s</title>" % label in page, "%s: page title is not %s" % (where, label))
    doc = proxy.find("Documentation")
    check(doc is not None and words(doc.text), "%s: no documentation" % where)
    check(words(doc.text) in words(page), "%s: the description is not on the page" % where)
    rows = property_rows(page)
    checked = 0
    for prop in proxy:
        if prop.tag not in PROPERTY_TAGS:
            continue
        pname = prop.get("name")
        pdoc = prop.find("Documentation")
        check(pdoc is not None and words(pdoc.text), "%s.%s: no documentation" % (where, pname))
        text = words(pdoc.text)
        row = rows.get(prop.get("label") or pname)
        check(row is not None, "%s.%s: no row on the help page" % (where, pname))
        check(row[0] == text, "%s.%s: the page shows %r" % (where, pname, row[0]))
        if prop.get("default_values") is not None:
            check(row[1].split() == prop.get("default_values").split(),
                "%s.%s: the page's default is %r" % (where, pname, row[1]))
        if prop.get("panel_visibility") != "never":
            for phrase in (stated_default(prop), stated_range(prop)):
                check(phrase is None or phrase in text,
                    "%s.%s: the documentation does not say %r" % (where, pname, phrase))
        checked += 1
    return checked


def main(argv):
    plugin, qch, xmls = argv[1], argv[2], argv[3:]
    pages = qch_pages(qch)
    proxies = properties = 0
    for path in xmls:
        for group in ET.parse(path).getroot().iter("ProxyGroup"):
            for proxy in group:
                if proxy.tag in PROXY_TAGS:
                    properties += check_proxy(group.get("name"), proxy, pages)
                    proxies += 1
    check(proxies > 0, "no proxies in %s" % xmls)
    # The plugin embeds the .qch as base64 text in several string constants (ParaView's
    # ProcessXML -base64): together, the long base64 runs of the library that are pieces of
    # the encoded .qch must cover it.
    with open(qch, "rb") as f:
        encoded = base64.b64encode(f.read())
    with open(plugin, "rb") as f:
        runs = re.findall(rb"[A-Za-z0-9+/=]{256,}", f.read())
    covered = sum(len(run) for run in runs if run in encoded)
    check(covered == len(encoded), "%s embeds %d of the %d base64 characters of %s"
        % (plugin, covered, len(encoded), qch))
    print("%d proxies, %d properties documented in %d help pages embedded in %s"
        % (proxies, properties, len(pages), plugin))
    print("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
