package macs.ofai.learning.command;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

/** One declaration of a command's options parses it and writes its usage (issues 26, 29). */
class CommandLineTest {

    private final CommandLine add = CommandLine.of("add", List.of(
            CommandLine.Option.value("--to", "//host/ID", "the module"),
            CommandLine.Option.value("--wait", "S", "[0-9]{1,6}", "seconds"),
            CommandLine.Option.flag("--new-space", "make the space")), List.of("<space>", "<folder>"));

    @Test
    void parsesOptionsAnywhereAndTheArguments() throws Exception {
        CommandLine.Parsed p = add.parse(List.of("lift", "--new-space", "--wait", "30", "feed"));
        assertEquals(List.of("lift", "feed"), p.arguments());
        assertEquals("feed", p.argument("<folder>").orElseThrow());
        assertTrue(p.has("--new-space"));
        assertEquals("30", p.value("--wait").orElseThrow());
        assertTrue(p.value("--to").isEmpty());
        assertFalse(p.help());
    }

    @Test
    void namesWhatDoesNotFit() {
        assertTrue(message(add, "lift", "feed", "--untill", "x").contains("unknown option '--untill'"));
        assertTrue(message(add, "lift", "feed", "--wait").contains("--wait needs S"));
        assertTrue(message(add, "lift", "feed", "--wait", "soon").contains("--wait needs S, not 'soon'"));
        assertTrue(message(add, "lift", "feed", "--new-space", "--new-space").contains("given twice"));
        assertTrue(message(add, "lift").contains("takes <space> <folder>, not [lift]"));
        assertTrue(message(add, "lift", "feed", "more").contains("takes <space> <folder>, not [lift, feed, more]"));
    }

    private static String message(CommandLine c, String... args) {
        return assertThrows(CommandLine.UsageException.class, () -> c.parse(List.of(args))).getMessage();
    }

    @Test
    void helpAnywhereBeforeTheEndOfOptions() throws Exception {
        assertTrue(add.parse(List.of("--untill", "-h")).help());
        assertTrue(add.parse(List.of("--help")).help());
        CommandLine.Parsed p = add.parse(List.of("--", "-h", "--help"));
        assertFalse(p.help());
        assertEquals(List.of("-h", "--help"), p.arguments());
    }

    @Test
    void optionalLeadingAndRepeatedArguments() throws Exception {
        CommandLine up = new CommandLine("add", List.of(CommandLine.Option.flag("--json", "json")), List.of(
                CommandLine.Argument.leading("<deployment.xml>", ".*\\.xml"), CommandLine.Argument.of("<space>"),
                CommandLine.Argument.parse("<folder>...")));
        CommandLine.Parsed p = up.parse(List.of("lab.xml", "lift", "a", "b"));
        assertEquals("lab.xml", p.argument("<deployment.xml>").orElseThrow());
        assertEquals(List.of("a", "b"), p.arguments("<folder>"));
        p = up.parse(List.of("lift", "a"));
        assertTrue(p.argument("<deployment.xml>").isEmpty(), "a word not of the form was taken for the deployment");
        assertEquals("lift", p.argument("<space>").orElseThrow());
        p = up.parse(List.of("lab.xml", "x.xml"));
        assertEquals("lab.xml", p.argument("<space>").orElseThrow(), "the optional took a word a required one needs");
        assertEquals(List.of("x.xml"), p.arguments("<folder>"));
        assertTrue(message(up, "lift").contains("takes [<deployment.xml>] <space> <folder>..., not [lift]"));
        assertEquals("usage: add [<deployment.xml>] [--json] <space> <folder>...", up.usage("usage: ", "  "));
        CommandLine any = CommandLine.of("predict", List.of(), List.of("<b>", "[<folder>...]"));
        assertEquals(List.of(), any.parse(List.of("lift")).arguments("<folder>"));
        assertTrue(message(any).contains("takes <b> [<folder>...]"));
    }

    @Test
    void requiredSeveralWordAndShortOptions() throws Exception {
        CommandLine record = CommandLine.of("Kurt2Record", List.of(
                CommandLine.Option.value("--world", "FILE", "the world").asRequired(),
                CommandLine.Option.values("--start", List.of("X", "Y", "DEG"), "-?[0-9.]+", "the start pose"),
                CommandLine.Option.value("--output", "DIR", "where").alias("-o")), List.of());
        CommandLine.Parsed p = record.parse(List.of("--start", "2.0", "6.0", "-45", "--world", "w", "-o", "out"));
        assertEquals(List.of("2.0", "6.0", "-45"), p.values("--start"));
        assertEquals("out", p.value("--output").orElseThrow());
        assertTrue(message(record, "--start", "1", "2", "3").contains("--world FILE is missing"));
        assertTrue(message(record, "--world", "w", "--start", "1", "2").contains("--start needs X Y DEG"));
        assertTrue(message(record, "--world", "w", "--start", "1", "north", "3")
                .contains("--start needs X Y DEG, not 'north' for Y"));
        assertTrue(message(record, "-x").contains("unknown option '-x'"));
        String usage = record.usage("usage: ", "  ");
        assertEquals("usage: Kurt2Record --world FILE [--start X Y DEG] [--output DIR]", usage);
        String help = CommandLine.help(List.of(record));
        assertTrue(help.contains("-o, --output DIR") && help.contains("the world"), help);
        String longHelp = CommandLine.help(List.of(CommandLine.of("x", List.of(CommandLine.Option.flag("--long",
                "word ".repeat(60).strip())), List.of())));
        assertTrue(longHelp.lines().allMatch(l -> l.length() <= 110), longHelp);
        assertTrue(longHelp.lines().skip(1).allMatch(l -> l.startsWith("          word")), longHelp);
    }

    @Test
    void optionsThatExcludeEachOther() throws Exception {
        CommandLine mm = CommandLine.of("ModuleManager", List.of(CommandLine.Option.flag("-r", "read test"),
                CommandLine.Option.flag("-c", "create test")), List.of("<config.xml>")).exclusive("-r", "-c");
        assertEquals("usage: ModuleManager [-r|-c] <config.xml>", mm.usage("usage: ", "  "));
        assertTrue(mm.parse(List.of("-c", "a.xml")).has("-c"));
        assertTrue(message(mm, "-r", "-c", "a.xml").contains("-r or -c, not both"));
    }

    @Test
    void theUsageListsEveryOptionOfTheDeclaration() {
        String usage = add.usage("usage: x ", "  ");
        for (CommandLine.Option o : add.options()) {
            assertTrue(usage.contains(o.name()), o.name() + " missing from " + usage);
        }
        assertTrue(usage.endsWith("<space> <folder>"), usage);
        String help = CommandLine.help(List.of(add));
        assertTrue(help.contains("--wait S") && help.contains("seconds"), help);
    }
}
