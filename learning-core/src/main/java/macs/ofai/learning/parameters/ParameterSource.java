package macs.ofai.learning.parameters;

import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;

/**
 * Where named parameter values come from: the {@code Parameter} elements of an LAModule file
 * (spec 3.2, annex A.2), or a map in code. A {@link Parameter} declaration reads its value from
 * here; the source knows where each value came from, so that every error can name it.
 */
public interface ParameterSource {

    /** Returns the value of {@code name}, stripped of surrounding white space, if it is given. */
    Optional<String> value(String name);

    /** Returns the names given, in the order given. */
    Set<String> names();

    /**
     * Returns the folder that relative paths are resolved against (the config file's), or null for
     * the working directory.
     */
    Path baseFolder();

    /**
     * Returns an exception saying {@code problem} about parameter {@code name}, naming where it
     * was given (file and line where there is one): {@code config/x.xml line 12: parameter
     * Threshold: 'abc' is not an integer}.
     */
    IllegalArgumentException error(String name, String problem, Throwable cause);

    /** Returns an exception saying that the required parameter {@code name} is missing. */
    IllegalArgumentException missing(String name);

    /** Returns {@link #error(String, String, Throwable)} without a cause. */
    default IllegalArgumentException error(String name, String problem) {
        return error(name, problem, null);
    }

    /** Returns whether {@code name} is given. */
    default boolean has(String name) {
        return value(name).isPresent();
    }

    /**
     * Returns a source over {@code values} given in code (no file): relative paths resolve against
     * the working directory, and errors read {@code parameter Name: problem}.
     */
    static ParameterSource of(Map<String, String> values) {
        Map<String, String> copy = Collections.unmodifiableMap(new LinkedHashMap<>(values));
        return new ParameterSource() {
            @Override
            public Optional<String> value(String name) {
                String v = copy.get(Objects.requireNonNull(name, "name"));
                return v == null ? Optional.empty() : Optional.of(v.strip());
            }

            @Override
            public Set<String> names() {
                return copy.keySet();
            }

            @Override
            public Path baseFolder() {
                return null;
            }

            @Override
            public IllegalArgumentException error(String name, String problem, Throwable cause) {
                return new IllegalArgumentException("parameter " + name + ": " + problem, cause);
            }

            @Override
            public IllegalArgumentException missing(String name) {
                return new IllegalArgumentException("parameter " + name + " is missing");
            }

            @Override
            public String toString() {
                return "ParameterSource" + copy.keySet();
            }
        };
    }
}
