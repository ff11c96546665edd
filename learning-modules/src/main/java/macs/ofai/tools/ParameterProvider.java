package macs.ofai.tools;

import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;

import macs.ofai.learning.data.PlainNumbers;

/**
 * The parameters of one learning-architecture module (spec 3.2): the {@code Parameter} elements of
 * an {@code LAModule} config file, with the file's {@code Type}, {@code ID} and {@code RegistryHost}.
 * A module's constructor takes one of these and reads every parameter once into typed fields.
 *
 * <p>Every getter names the parameter in its error, and, where the parameters came from a file,
 * that file and the line of the parameter ({@code config/x.xml line 12: parameter Threshold: 'abc'
 * is not an integer}). Values are stripped of surrounding white space (the spec's examples put
 * values on lines of their own). Numbers are plain decimal numbers ({@link PlainNumbers}): ASCII
 * digits, no hex, no Java suffixes, no Infinity or NaN, nothing that overflows its type. Relative paths ({@link #getPath}) are resolved against the
 * directory of the config file, or the working directory where there is no file.
 */
public final class ParameterProvider {

    /** One parameter value and the line it was found on (0 where unknown). */
    public record Value(String text, int line) {
        public Value {
            Objects.requireNonNull(text, "value");
        }
    }

    private final Map<String, Value> values;
    private final Path source;
    private final String moduleID;
    private final String registryHost;
    private final String type;
    private final int parametersLine;

    /**
     * @param values       parameter name to value, in file order
     * @param source       the config file they came from, or null
     * @param type         the LAModule's Type, or null
     * @param moduleID     the LAModule's ID, or null
     * @param registryHost the LAModule's RegistryHost, or null
     */
    public ParameterProvider(Map<String, Value> values, Path source, String type, String moduleID,
            String registryHost) {
        this(values, source, type, moduleID, registryHost, 0);
    }

    /**
     * As above, with the line of the file's {@code Parameters} element, named in the error about a
     * missing parameter.
     */
    public ParameterProvider(Map<String, Value> values, Path source, String type, String moduleID,
            String registryHost, int parametersLine) {
        this.parametersLine = parametersLine;
        this.values = Collections.unmodifiableMap(new LinkedHashMap<>(values));
        this.source = source;
        this.type = type;
        this.moduleID = moduleID;
        this.registryHost = registryHost;
    }

    /** Parameters given in code (no file): name to value. */
    public static ParameterProvider of(Map<String, String> values) {
        return of(values, null);
    }

    /** Parameters given in code for the module of ID {@code moduleID}. */
    public static ParameterProvider of(Map<String, String> values, String moduleID) {
        Map<String, Value> m = new LinkedHashMap<>();
        values.forEach((k, v) -> m.put(k, new Value(v, 0)));
        return new ParameterProvider(m, null, null, moduleID, null);
    }

    /** The config file the parameters came from, or null. */
    public Path getSource() {
        return source;
    }

    /** The module's ID (LAModule {@code ID}), or null where none was given. */
    public String getModuleID() {
        return moduleID;
    }

    /** The LAModule's {@code RegistryHost}, or null. */
    public String getRegistryHost() {
        return registryHost;
    }

    /** The LAModule's {@code Type}, or null. */
    public String getType() {
        return type;
    }

    /** The names of all parameters, in file order. */
    public Set<String> names() {
        return values.keySet();
    }

    /** Whether parameter {@code name} is given. */
    public boolean has(String name) {
        return values.containsKey(name);
    }

    /** The line of parameter {@code name} in its file, 0 where unknown or absent. */
    public int lineOf(String name) {
        Value v = values.get(name);
        return v == null ? 0 : v.line();
    }

    /**
     * The value of {@code name}, stripped.
     *
     * @throws ParameterException if it is absent
     */
    public String getString(String name) {
        Value v = values.get(name);
        if (v == null) {
            throw new ParameterException(name, where(parametersLine) + "parameter " + name + " is missing"
                    + (parametersLine > 0 ? " from Parameters" : ""));
        }
        return v.text().strip();
    }

    /** The value of {@code name}, stripped, if given. */
    public Optional<String> getOptionalString(String name) {
        Value v = values.get(name);
        return v == null ? Optional.empty() : Optional.of(v.text().strip());
    }

    /** The value of {@code name}, or {@code fallback} where it is absent. */
    public String getString(String name, String fallback) {
        return getOptionalString(name).orElse(fallback);
    }

    /** @throws ParameterException if absent or not an int */
    public int getInt(String name) {
        String s = getString(name);
        try {
            return PlainNumbers.parseInt(s);
        } catch (NumberFormatException e) {
            throw wrong(name, s, "an integer", e);
        }
    }

    /** The int value of {@code name} if given. @throws ParameterException if not an int */
    public Optional<Integer> getOptionalInt(String name) {
        return has(name) ? Optional.of(getInt(name)) : Optional.empty();
    }

    public int getInt(String name, int fallback) {
        return has(name) ? getInt(name) : fallback;
    }

    /** @throws ParameterException if absent or not a long */
    public long getLong(String name) {
        String s = getString(name);
        try {
            return PlainNumbers.parseLong(s);
        } catch (NumberFormatException e) {
            throw wrong(name, s, "an integer", e);
        }
    }

    public Optional<Long> getOptionalLong(String name) {
        return has(name) ? Optional.of(getLong(name)) : Optional.empty();
    }

    public long getLong(String name, long fallback) {
        return has(name) ? getLong(name) : fallback;
    }

    /**
     * The value of {@code name} as a plain decimal number ({@link PlainNumbers}).
     *
     * @throws ParameterException if absent, not a plain decimal number (Infinity, NaN, hex, Java
     *         suffixes and other scripts' digits are not) or too large for a double
     */
    public double getDouble(String name) {
        String s = getString(name);
        double d = PlainNumbers.parseDouble(s);
        if (Double.isNaN(d)) {
            throw wrong(name, s, PlainNumbers.isPlainDecimal(s) ? "a finite number (it is too large for a double)"
                    : "a number (plain decimal digits only)", null);
        }
        return d;
    }

    public Optional<Double> getOptionalDouble(String name) {
        return has(name) ? Optional.of(getDouble(name)) : Optional.empty();
    }

    public double getDouble(String name, double fallback) {
        return has(name) ? getDouble(name) : fallback;
    }

    /** {@code true} or {@code false} (any case). @throws ParameterException otherwise or if absent */
    public boolean getBoolean(String name) {
        String s = getString(name);
        if (s.equalsIgnoreCase("true")) {
            return true;
        }
        if (s.equalsIgnoreCase("false")) {
            return false;
        }
        throw wrong(name, s, "true or false", null);
    }

    public Optional<Boolean> getOptionalBoolean(String name) {
        return has(name) ? Optional.of(getBoolean(name)) : Optional.empty();
    }

    public boolean getBoolean(String name, boolean fallback) {
        return has(name) ? getBoolean(name) : fallback;
    }

    /**
     * The value of {@code name} as a path; a relative one is resolved against the directory of the
     * config file (the working directory where the parameters did not come from a file).
     */
    public Path getPath(String name) {
        String s = getString(name);
        if (s.isEmpty()) {
            throw wrong(name, s, "a path", null);
        }
        try {
            Path p = Path.of(s);
            if (p.isAbsolute() || source == null) {
                return p.toAbsolutePath().normalize();
            }
            Path dir = source.toAbsolutePath().getParent();
            return dir.resolve(p).normalize();
        } catch (java.nio.file.InvalidPathException e) {
            throw wrong(name, s, "a path", e);
        }
    }

    public Optional<Path> getOptionalPath(String name) {
        return has(name) ? Optional.of(getPath(name)) : Optional.empty();
    }

    /**
     * One of {@code allowed} (case-insensitive), returned as written in {@code allowed}.
     *
     * @throws ParameterException if absent or none of them
     */
    public String getChoice(String name, String... allowed) {
        String s = getString(name);
        for (String a : allowed) {
            if (a.equalsIgnoreCase(s)) {
                return a;
            }
        }
        throw wrong(name, s, "one of " + String.join(", ", allowed), null);
    }

    /** A ParameterException for {@code name}, with file and line, saying {@code problem}. */
    public ParameterException error(String name, String problem) {
        return new ParameterException(name, where(lineOf(name)) + "parameter " + name + ": " + problem);
    }

    /** A ParameterException for {@code name}, with file and line, saying {@code problem}. */
    public ParameterException error(String name, String problem, Throwable cause) {
        return new ParameterException(name, where(lineOf(name)) + "parameter " + name + ": " + problem, cause);
    }

    private ParameterException wrong(String name, String value, String expected, Throwable cause) {
        return new ParameterException(name, where(lineOf(name)) + "parameter " + name + ": '" + value
                + "' is not " + expected, cause);
    }

    private String where(int line) {
        if (source == null) {
            return moduleID == null ? "" : "module " + moduleID + ": ";
        }
        return source + (line > 0 ? " line " + line : "") + ": ";
    }

    @Override
    public String toString() {
        return "ParameterProvider[" + (source != null ? source + ", " : "") + values.keySet() + "]";
    }
}
