package macs.ofai.tools;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

/** One declaration of a command's options parses it and writes its usage (issue 29, item 4). */
class CommandLineTest {

    private final CommandLine add = new CommandLine("add", List.of(
            CommandLine.Option.value("--to", "//host/ID", "the module"),
            CommandLine.Option.value("--wait", "S", "[0-9]{1,6}", "seconds"),
            CommandLine.Option.flag("--new-space", "make the space")), List.of("<space>", "<folder>"));

    @Test
    void parsesOptionsAnywhereAndTheArguments() throws Exception {
        CommandLine.Parsed p = add.parse(List.of("lift", "--new-space", "--wait", "30", "feed"));
        assertEquals(List.of("lift", "feed"), p.arguments());
        assertTrue(p.has("--new-space"));
        assertEquals("30", p.value("--wait").orElseThrow());
        assertTrue(p.value("--to").isEmpty());
    }

    @Test
    void namesWhatDoesNotFit() {
        assertTrue(message(List.of("lift", "feed", "--untill", "x")).contains("unknown option '--untill'"));
        assertTrue(message(List.of("lift", "feed", "--wait")).contains("--wait needs S"));
        assertTrue(message(List.of("lift", "feed", "--wait", "soon")).contains("--wait needs S, not 'soon'"));
        assertTrue(message(List.of("lift", "feed", "--new-space", "--new-space")).contains("given twice"));
        assertTrue(message(List.of("lift")).contains("takes <space> <folder>, not [lift]"));
    }

    private String message(List<String> args) {
        return assertThrows(CommandLine.UsageException.class, () -> add.parse(args)).getMessage();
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
