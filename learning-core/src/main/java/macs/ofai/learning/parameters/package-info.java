/**
 * Typed declarations of the parameters of the learning architecture's modules (spec 3.2, annex
 * A.2): one {@link macs.ofai.learning.parameters.Parameter} per parameter carries its name, type,
 * default, range and description, and is at once the check of a config file, the reader of the
 * value and the row of the documented parameter table. The core's configurable algorithms (the
 * event characterisers) declare theirs here; the modules' schema in {@code macs.ofai.tools} is
 * built from the same declarations.
 */
package macs.ofai.learning.parameters;
