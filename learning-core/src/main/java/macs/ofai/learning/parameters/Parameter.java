package macs.ofai.learning.parameters;

import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Predicate;

/**
 * One parameter, declared once: its name, type, default, range and description. The declaration
 * is at once the schema a config file is checked against ({@code ModuleManager -r}), the reader
 * the module takes its value with, and the row of the module's documented parameter table (so a
 * default is written in one place only). Immutable; the refining methods return new declarations.
 *
 * <pre>{@code
 * static final Parameter<Integer> HIDDEN_UNITS = Parameter.integer("HiddenUnits", 1, 4096)
 *         .withDefault(8).description("neural network: hidden units");
 * int hidden = HIDDEN_UNITS.get(source);   // 8 where the config does not give it
 * }</pre>
 *
 * @param <T> the value's type
 */
public final class Parameter<T> {

    private final String name;
    private final ParameterType<T> type;
    private final String description;
    private final boolean required;
    private final T defaultValue;
    private final String defaultText;
    /** Whether the default is {@link #defaultText} parsed at each read rather than {@link #defaultValue}. */
    private final boolean parsedDefault;
    private final Predicate<? super T> constraint;
    private final String range;

    private Parameter(String name, ParameterType<T> type, String description, boolean required, T defaultValue,
            String defaultText, Predicate<? super T> constraint, String range) {
        this(name, type, description, required, defaultValue, defaultText, false, constraint, range);
    }

    private Parameter(String name, ParameterType<T> type, String description, boolean required, T defaultValue,
            String defaultText, boolean parsedDefault, Predicate<? super T> constraint, String range) {
        this.parsedDefault = parsedDefault;
        this.name = requireName(name);
        this.type = Objects.requireNonNull(type, "type");
        this.description = Objects.requireNonNull(description, "description");
        this.required = required;
        this.defaultValue = defaultValue;
        this.defaultText = defaultText;
        this.constraint = constraint;
        this.range = range;
    }

    static String requireName(String name) {
        Objects.requireNonNull(name, "name");
        if (name.isBlank() || !name.equals(name.strip())) {
            throw new IllegalArgumentException("a parameter name must be non-blank and stripped: '" + name + "'");
        }
        return name;
    }

    /** An optional parameter of {@code type} without a default. */
    public static <T> Parameter<T> of(String name, ParameterType<T> type) {
        return new Parameter<>(name, type, "", false, null, null, null, null);
    }

    /** Non-empty text. */
    public static Parameter<String> string(String name) {
        return of(name, ParameterType.string());
    }

    /** A 32-bit integer. */
    public static Parameter<Integer> integer(String name) {
        return of(name, ParameterType.integer());
    }

    /**
     * A 32-bit integer in {@code min..max} ({@link Integer#MAX_VALUE} for no upper bound).
     */
    public static Parameter<Integer> integer(String name, int min, int max) {
        return integer(name).within(v -> v >= min && v <= max, min + ".." + (max == Integer.MAX_VALUE ? "" : max));
    }

    /** A 64-bit integer. */
    public static Parameter<Long> longInteger(String name) {
        return of(name, ParameterType.longInteger());
    }

    /** A 64-bit integer in {@code min..max} ({@link Long#MAX_VALUE} for no upper bound). */
    public static Parameter<Long> longInteger(String name, long min, long max) {
        return longInteger(name).within(v -> v >= min && v <= max, min + ".." + (max == Long.MAX_VALUE ? "" : max));
    }

    /** A finite decimal number; narrow it with {@link #within}. */
    public static Parameter<Double> decimal(String name) {
        return of(name, ParameterType.decimal());
    }

    /** {@code true} or {@code false}. */
    public static Parameter<Boolean> flag(String name) {
        return of(name, ParameterType.flag());
    }

    /** One of {@code allowed}, returned as written there. */
    public static Parameter<String> choice(String name, String... allowed) {
        return of(name, ParameterType.choice(allowed));
    }

    /** A constant of {@code type}, by name. */
    public static <E extends Enum<E>> Parameter<E> choice(String name, Class<E> type) {
        return of(name, ParameterType.choice(type));
    }

    /** A path, relative ones resolved against the config file's folder. */
    public static Parameter<Path> path(String name) {
        return of(name, ParameterType.path());
    }

    /** A comma-separated list of non-empty items. */
    public static Parameter<List<String>> list(String name) {
        return of(name, ParameterType.list());
    }

    /** Returns this declaration with the description {@code text} (one line, for the table). */
    public Parameter<T> description(String text) {
        return new Parameter<>(name, type, text, required, defaultValue, defaultText, parsedDefault, constraint, range);
    }

    /** Returns this declaration, optional, taking {@code value} where the parameter is not given. */
    public Parameter<T> withDefault(T value) {
        Objects.requireNonNull(value, "default");
        if (constraint != null && !constraint.test(value)) {
            throw new IllegalArgumentException("parameter " + name + ": default " + value + " outside " + range);
        }
        return new Parameter<>(name, type, description, false, value, type.format(value), constraint, range);
    }

    /**
     * Returns this declaration, optional, taking the value of {@code text} where the parameter is
     * not given; the text is parsed at each read, so that a default may depend on the environment
     * (a URL without a port takes the registry port of the moment).
     */
    public Parameter<T> withDefaultText(String text) {
        Objects.requireNonNull(text, "default");
        return new Parameter<>(name, type, description, false, null, text, true, constraint, range);
    }

    /**
     * Returns this declaration, optional, without a value where it is not given; {@code meaning}
     * says what its absence means, for the table ("all streams", "none").
     */
    public Parameter<T> absentMeans(String meaning) {
        return new Parameter<>(name, type, description, false, null, Objects.requireNonNull(meaning), constraint, range);
    }

    /** Returns this declaration, required. */
    public Parameter<T> required() {
        return new Parameter<>(name, type, description, true, null, null, constraint, range);
    }

    /**
     * Returns this declaration accepting only values that pass {@code ok}; {@code range} says which
     * ({@code "2..256"}, {@code "(0, 1]"}) in errors and in the table.
     */
    public Parameter<T> within(Predicate<? super T> ok, String range) {
        Objects.requireNonNull(ok, "ok");
        Objects.requireNonNull(range, "range");
        Predicate<? super T> both = constraint == null ? ok : v -> constraint.test(v) && ok.test(v);
        String r = this.range == null ? range : this.range + ", " + range;
        return new Parameter<>(name, type, description, required, defaultValue, defaultText, parsedDefault, both, r);
    }

    /** Returns the parameter's name. */
    public String name() {
        return name;
    }

    /** Returns the description. */
    public String description() {
        return description;
    }

    /** Returns whether the parameter must be given. */
    public boolean isRequired() {
        return required;
    }

    /** Returns the type and range, for the table: {@code integer in 2..256}. */
    public String typeDescription() {
        return range == null ? type.description() : type.description() + " in " + range;
    }

    /** Returns the default for the table: the value, what absence means, or "required". */
    public String defaultDescription() {
        if (required) {
            return "required";
        }
        return defaultText == null ? "—" : defaultText;
    }

    /** Returns the default value, if the declaration has one. */
    public Optional<T> defaultValue() {
        return Optional.ofNullable(defaultValue);
    }

    /** Returns whether the parameter is given in {@code source}. */
    public boolean isGiven(ParameterSource source) {
        return source.has(name);
    }

    /**
     * Returns the value given in {@code source}, checked, if it is given.
     *
     * @throws IllegalArgumentException from the source, naming the parameter, if the value is
     *         malformed or out of range
     */
    public Optional<T> find(ParameterSource source) {
        Optional<String> text = source.value(name);
        if (text.isEmpty()) {
            return Optional.empty();
        }
        T v = type.parse(text.get(), name, source);
        if (constraint != null && !constraint.test(v)) {
            throw source.error(name, text.get() + " outside " + range);
        }
        return Optional.of(v);
    }

    /**
     * Returns the value given in {@code source}, or the default where it is not given (null where
     * an optional parameter has no default).
     *
     * @throws IllegalArgumentException from the source, naming the parameter, if a required one
     *         is missing or the value is malformed or out of range
     */
    public T get(ParameterSource source) {
        Optional<T> v = find(source);
        if (v.isPresent()) {
            return v.get();
        }
        if (required) {
            throw source.missing(name);
        }
        if (parsedDefault) {
            return type.parse(defaultText, name, source);
        }
        return defaultValue;
    }

    /**
     * Returns {@code value}, a value of this parameter set in code rather than read (a record's
     * component), after checking it against the declared range.
     *
     * @throws IllegalArgumentException {@code parameter Name: value outside range}
     */
    public T require(T value) {
        Objects.requireNonNull(value, name);
        if (constraint != null && !constraint.test(value)) {
            throw new IllegalArgumentException("parameter " + name + ": " + type.format(value) + " outside " + range);
        }
        return value;
    }

    /** Checks the value in {@code source} as {@link #get} does. */
    public void check(ParameterSource source) {
        get(source);
    }

    @Override
    public String toString() {
        return "Parameter " + name + " (" + typeDescription() + ", " + defaultDescription() + ")";
    }
}
