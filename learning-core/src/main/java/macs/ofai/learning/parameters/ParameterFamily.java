package macs.ofai.learning.parameters;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.function.Predicate;

/**
 * A family of parameters named by a prefix and a rest the module interprets, declared once:
 * {@code Threshold:<comparator>[:<channel>]}, each a value of one type.
 *
 * @param <T> the values' type
 */
public final class ParameterFamily<T> {

    private final String prefix;
    private final String pattern;
    private final ParameterType<T> type;
    private final String description;
    private final Predicate<? super T> constraint;
    private final String range;

    private ParameterFamily(String prefix, String pattern, ParameterType<T> type, String description,
            Predicate<? super T> constraint, String range) {
        this.prefix = Parameter.requireName(prefix);
        this.pattern = Objects.requireNonNull(pattern, "pattern");
        this.type = Objects.requireNonNull(type, "type");
        this.description = Objects.requireNonNull(description, "description");
        this.constraint = constraint;
        this.range = range;
    }

    /**
     * A family of names starting with {@code prefix}; {@code pattern} shows the whole name for the
     * table ({@code Threshold:<comparator>[:<channel>]}).
     */
    public static <T> ParameterFamily<T> of(String prefix, String pattern, ParameterType<T> type) {
        return new ParameterFamily<>(prefix, pattern, type, "", null, null);
    }

    /** Returns this family with the description {@code text}. */
    public ParameterFamily<T> description(String text) {
        return new ParameterFamily<>(prefix, pattern, type, text, constraint, range);
    }

    /** Returns this family accepting only values that pass {@code ok}, {@code range} saying which. */
    public ParameterFamily<T> within(Predicate<? super T> ok, String range) {
        return new ParameterFamily<>(prefix, pattern, type, description, ok, range);
    }

    /** Returns the prefix. */
    public String prefix() {
        return prefix;
    }

    /** Returns the name pattern shown in the table. */
    public String pattern() {
        return pattern;
    }

    /** Returns the description. */
    public String description() {
        return description;
    }

    /** Returns the type and range, for the table. */
    public String typeDescription() {
        return range == null ? type.description() : type.description() + " in " + range;
    }

    /** Returns whether {@code name} belongs to this family (the prefix and something after it). */
    public boolean matches(String name) {
        return name.startsWith(prefix) && name.length() > prefix.length();
    }

    /**
     * Returns every member given in {@code source}: the rest of its name after the prefix, to its
     * checked value, in the order given.
     *
     * @throws IllegalArgumentException from the source, naming the member, if a value is malformed
     *         or out of range
     */
    public Map<String, T> read(ParameterSource source) {
        Map<String, T> out = new LinkedHashMap<>();
        for (String n : source.names()) {
            if (matches(n)) {
                String text = source.value(n).orElseThrow();
                T v = type.parse(text, n, source);
                if (constraint != null && !constraint.test(v)) {
                    throw source.error(n, text + " outside " + range);
                }
                out.put(n.substring(prefix.length()), v);
            }
        }
        return out;
    }

    @Override
    public String toString() {
        return "ParameterFamily " + pattern;
    }
}
