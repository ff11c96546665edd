package macs.ofai.tools;

import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterSource;

/**
 * The parameters of one learning-architecture module (spec 3.2): the {@code Parameter} elements of
 * an {@code LAModule} config file, with the file's {@code Type}, {@code ID} and {@code RegistryHost}.
 * A module's constructor takes one of these and reads every parameter once, through its
 * {@link Parameter} declarations, into typed fields.
 *
 * <p>Every error names the parameter and, where the parameters came from a file, that file and
 * the line of the parameter ({@code config/x.xml line 12: parameter Threshold: 'abc' is not an
 * integer}). Values are stripped of surrounding white space (the spec's examples put values on
 * lines of their own). Relative paths are resolved against the directory of the config file, or
 * the working directory where there is no file.
 */
public final class ParameterProvider implements ParameterSource {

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
     * @param values         parameter name to value, in file order
     * @param source         the config file they came from, or null
     * @param type           the LAModule's Type, or null
     * @param moduleID       the LAModule's ID, or null
     * @param registryHost   the LAModule's RegistryHost, or null
     * @param parametersLine the line of the file's {@code Parameters} element (named in the error
     *                       about a missing parameter), 0 where unknown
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

    /** Returns parameters given in code (no file): name to value. */
    public static ParameterProvider of(Map<String, String> values) {
        return of(values, null);
    }

    /** Returns parameters given in code for the module of ID {@code moduleID}. */
    public static ParameterProvider of(Map<String, String> values, String moduleID) {
        Map<String, Value> m = new LinkedHashMap<>();
        values.forEach((k, v) -> m.put(k, new Value(v, 0)));
        return new ParameterProvider(m, null, null, moduleID, null, 0);
    }

    /** Returns the config file the parameters came from, or null. */
    public Path getSource() {
        return source;
    }

    /** Returns the module's ID (LAModule {@code ID}), or null where none was given. */
    public String getModuleID() {
        return moduleID;
    }

    /** Returns the LAModule's {@code RegistryHost}, or null. */
    public String getRegistryHost() {
        return registryHost;
    }

    /** Returns the LAModule's {@code Type}, or null. */
    public String getType() {
        return type;
    }

    @Override
    public Set<String> names() {
        return values.keySet();
    }

    @Override
    public Optional<String> value(String name) {
        Value v = values.get(Objects.requireNonNull(name, "name"));
        return v == null ? Optional.empty() : Optional.of(v.text().strip());
    }

    @Override
    public Path baseFolder() {
        return source == null ? null : source.toAbsolutePath().getParent();
    }

    /** Returns the line of parameter {@code name} in its file, 0 where unknown or absent. */
    public int lineOf(String name) {
        Value v = values.get(name);
        return v == null ? 0 : v.line();
    }

    @Override
    public ParameterException missing(String name) {
        return new ParameterException(name, where(parametersLine) + "parameter " + name + " is missing"
                + (parametersLine > 0 ? " from Parameters" : ""));
    }

    /** Returns a ParameterException for {@code name}, with file and line, saying {@code problem}. */
    @Override
    public ParameterException error(String name, String problem) {
        return error(name, problem, null);
    }

    /** Returns a ParameterException for {@code name}, with file and line, saying {@code problem}. */
    @Override
    public ParameterException error(String name, String problem, Throwable cause) {
        return new ParameterException(name, where(lineOf(name)) + "parameter " + name + ": " + problem, cause);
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
