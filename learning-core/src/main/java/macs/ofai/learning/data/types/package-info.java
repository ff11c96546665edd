/**
 * Basic data types (spec 2.2.1): any class with a {@code String} constructor and a round-tripping
 * {@code toString()}; the project's Index, Action, ColorBlob and Point2dFeature; and the
 * {@link macs.ofai.learning.data.types.DataTypeRegistry}, the only way a stored type name becomes a
 * class.
 */
package macs.ofai.learning.data.types;
