package macs.ofai.learning.parameters;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * Parameters that belong together (those of one algorithm, of one module), with a title for the
 * documentation. A module's schema is made of groups; "is any option of the GraphPartitioner
 * given?" is {@link #firstGiven} over the group's declarations, never over a second list of names.
 *
 * @param title      heading of the group in the parameter table ("GraphPartitioner")
 * @param parameters the single parameters, in table order
 * @param families   the families, in table order
 */
public record ParameterGroup(String title, List<Parameter<?>> parameters, List<ParameterFamily<?>> families) {

    public ParameterGroup {
        Objects.requireNonNull(title, "title");
        parameters = List.copyOf(parameters);
        families = List.copyOf(families);
    }

    /** A group of single parameters. */
    public static ParameterGroup of(String title, Parameter<?>... parameters) {
        return new ParameterGroup(title, List.of(parameters), List.of());
    }

    /** Returns this group with {@code family} added. */
    public ParameterGroup with(ParameterFamily<?> family) {
        List<ParameterFamily<?>> f = new ArrayList<>(families);
        f.add(family);
        return new ParameterGroup(title, parameters, f);
    }

    /** Returns whether {@code name} is one of this group's parameters or a member of a family. */
    public boolean declares(String name) {
        return parameters.stream().anyMatch(p -> p.name().equals(name))
                || families.stream().anyMatch(f -> f.matches(name));
    }

    /** Returns the name of the first of this group's parameters given in {@code source}. */
    public Optional<String> firstGiven(ParameterSource source) {
        for (String n : source.names()) {
            if (declares(n)) {
                return Optional.of(n);
            }
        }
        return Optional.empty();
    }

    /**
     * Checks every parameter of the group that {@code source} gives, and that every required one
     * is given.
     *
     * @throws IllegalArgumentException from the source, naming the first parameter at fault
     */
    public void check(ParameterSource source) {
        for (Parameter<?> p : parameters) {
            p.check(source);
        }
        for (ParameterFamily<?> f : families) {
            f.read(source);
        }
    }
}
