package macs.ofai.tools;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterFamily;
import macs.ofai.learning.parameters.ParameterGroup;

/**
 * The parameters a module class accepts, made of {@link Parameter} declarations: the module's own
 * group first, then the groups of the algorithms it configures (the GraphPartitioner's options,
 * an event characteriser's settings), plus rules over several parameters. A module declares one
 * as {@code public static final ParameterSchema PARAMETERS}; its constructor checks its
 * ParameterProvider against it first, {@code ModuleManager -r} checks a config file against it
 * without creating the module, and {@link ParameterTables} renders it as the module's documented
 * parameter table. Unknown parameters are errors (a misspelt name would otherwise be silently
 * ignored); the parameters every module takes ({@link ModuleParameters#COMMON}) are known to all.
 */
public final class ParameterSchema {

    private final List<ParameterGroup> groups;
    private final List<Consumer<ParameterProvider>> rules;

    private ParameterSchema(List<ParameterGroup> groups, List<Consumer<ParameterProvider>> rules) {
        this.groups = List.copyOf(groups);
        this.rules = List.copyOf(rules);
    }

    /** A schema of {@code module}'s own parameters (the table's first group). */
    public static ParameterSchema of(String module, Parameter<?>... own) {
        return new ParameterSchema(List.of(ParameterGroup.of(module, own)), List.of());
    }

    /** Returns this schema with {@code more} of the module's own parameters. */
    public ParameterSchema and(Parameter<?>... more) {
        ParameterGroup own = groups.get(0);
        List<Parameter<?>> p = new ArrayList<>(own.parameters());
        p.addAll(List.of(more));
        return replaceOwn(new ParameterGroup(own.title(), p, own.families()));
    }

    /** Returns this schema with the family {@code f} among the module's own parameters. */
    public ParameterSchema and(ParameterFamily<?> f) {
        return replaceOwn(groups.get(0).with(f));
    }

    private ParameterSchema replaceOwn(ParameterGroup own) {
        List<ParameterGroup> g = new ArrayList<>(groups);
        g.set(0, own);
        return new ParameterSchema(g, rules);
    }

    /** Returns this schema with the parameters of {@code group} (an algorithm's) added. */
    public ParameterSchema with(ParameterGroup group) {
        List<ParameterGroup> g = new ArrayList<>(groups);
        g.add(Objects.requireNonNull(group, "group"));
        return new ParameterSchema(g, rules);
    }

    /** Returns this schema with a rule over several parameters ("ID, or the three reader parameters"). */
    public ParameterSchema rule(Consumer<ParameterProvider> rule) {
        List<Consumer<ParameterProvider>> r = new ArrayList<>(rules);
        r.add(Objects.requireNonNull(rule, "rule"));
        return new ParameterSchema(groups, r);
    }

    /** Returns the groups: the module's own first. */
    public List<ParameterGroup> groups() {
        return groups;
    }

    /** Returns whether {@code name} is a parameter of this schema or one every module takes. */
    public boolean declares(String name) {
        return ModuleParameters.COMMON.declares(name) || groups.stream().anyMatch(g -> g.declares(name));
    }

    /**
     * Checks {@code p}: no unknown parameter, every required one present, every value of its type
     * and range, every rule.
     *
     * @throws ParameterException naming file, line and parameter of the first fault
     */
    public void check(ParameterProvider p) {
        for (String n : p.names()) {
            if (!declares(n)) {
                List<String> known = new ArrayList<>();
                for (ParameterGroup g : groups) {
                    g.parameters().forEach(x -> known.add(x.name()));
                    g.families().forEach(f -> known.add(f.pattern()));
                }
                throw p.error(n, "unknown parameter (this module accepts " + String.join(", ", known) + ")");
            }
        }
        groups.forEach(g -> g.check(p));
        ModuleParameters.COMMON.check(p);
        rules.forEach(r -> r.accept(p));
    }

    @Override
    public String toString() {
        List<String> names = new ArrayList<>();
        groups.forEach(g -> g.parameters().forEach(x -> names.add(x.name())));
        return "ParameterSchema" + names;
    }
}
