/**
 * Comparison of trajectories (spec 2.4, DESIGN 4): the {@link macs.ofai.learning.comparison.Comparator}
 * interface, the built-in comparators for Double (area, correlation), Index, Action, ColorBlob and
 * Point2dFeature, the common time axis, and the {@link macs.ofai.learning.comparison.ComparatorFactory}
 * that finds comparators through {@link java.util.ServiceLoader}.
 */
package macs.ofai.learning.comparison;
