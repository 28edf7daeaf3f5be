#!/usr/bin/env python3
"""Adds zh_CN translations to translations/wltcl_zh_CN.ts.

lupdate cannot see our contexts (the classes live in namespaces declared in headers it does not
resolve), so new strings are added here: `add-translations.py CONTEXT SOURCE TRANSLATION ...`
in triples, or `--remove CONTEXT SOURCE` for strings no longer in the code. A source with %n is
written as a numerus message. Existing messages are left alone.
"""
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

TS = Path(__file__).resolve().parent.parent / "translations" / "wltcl_zh_CN.ts"


def context_of(root, name):
    for context in root.findall("context"):
        if context.findtext("name") == name:
            return context
    context = ElementTree.SubElement(root, "context")
    ElementTree.SubElement(context, "name").text = name
    return context


def add(root, context_name, source, translation):
    context = context_of(root, context_name)
    if any(m.findtext("source") == source for m in context.findall("message")):
        return
    message = ElementTree.SubElement(context, "message")
    ElementTree.SubElement(message, "source").text = source
    element = ElementTree.SubElement(message, "translation")
    if "%n" in source:
        message.set("numerus", "yes")
        ElementTree.SubElement(element, "numerusform").text = translation
    else:
        element.text = translation


def remove(root, context_name, source):
    context = context_of(root, context_name)
    for message in context.findall("message"):
        if message.findtext("source") == source:
            context.remove(message)


def main(arguments):
    tree = ElementTree.parse(TS)
    root = tree.getroot()
    if arguments[:1] == ["--remove"]:
        remove(root, arguments[1], arguments[2])
    else:
        if len(arguments) % 3:
            sys.exit("usage: add-translations.py CONTEXT SOURCE TRANSLATION [...] | --remove CONTEXT SOURCE")
        for i in range(0, len(arguments), 3):
            add(root, *arguments[i:i + 3])
    ElementTree.indent(tree, space="    ")
    body = ElementTree.tostring(root, encoding="unicode")
    TS.write_text('<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + body + "\n", encoding="utf-8")


if __name__ == "__main__":
    main(sys.argv[1:])
