package macs.ofai.learning.io.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.Xmllint;

/**
 * The reader checks the structure dtd/GenericTrajectory.dtd prescribes: on structural variations of
 * a valid file it accepts exactly what xmllint (an independent validator, given the DTD) accepts.
 */
class ReaderAgreesWithTheDtdTest {
    private static final String HEAD = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            + "<!DOCTYPE GenericTrajectory SYSTEM \"GenericTrajectory.dtd\">\n";
    private static final String ID = "<Id>c</Id>";
    private static final String TYPE = "<Type>java.lang.Double</Type>";
    private static final String BEGIN = "<BeginOfActionApplication>1</BeginOfActionApplication>";
    private static final String END = "<EndOfActionApplication>2</EndOfActionApplication>";
    private static final String D1 = "<Datum><Time>1</Time><Data>0.5</Data></Datum>";
    private static final String D2 = "<Datum><Time>2</Time><Data>1.5</Data></Datum>";

    private static String doc(String... parts) {
        return HEAD + "<GenericTrajectory>" + String.join("\n", parts) + "</GenericTrajectory>\n";
    }

    private static String sets(String... data) {
        return "<DataSets>" + String.join("\n", data) + "</DataSets>";
    }

    @Test
    void acceptsExactlyWhatXmllintAccepts(@TempDir Path dir) throws Exception {
        Xmllint.require();
        Map<String, String> cases = new LinkedHashMap<>();
        cases.put("valid", doc(ID, TYPE, BEGIN, END, sets(D1, D2)));
        cases.put("valid, empty DataSets", doc(ID, TYPE, BEGIN, END, "<DataSets/>"));
        cases.put("valid, comments and white space", doc("  <!-- c -->\n", ID, "\n\t", TYPE, BEGIN, END,
                sets("\n  <!-- x -->  ", D1, "\n", D2, "  ")));
        cases.put("valid, CDATA", doc(ID, TYPE, BEGIN, END, sets("<Datum><Time>1</Time><Data><![CDATA[2.5]]></Data></Datum>")));
        cases.put("Id and Type swapped", doc(TYPE, ID, BEGIN, END, sets(D1)));
        cases.put("Begin and End swapped", doc(ID, TYPE, END, BEGIN, sets(D1)));
        cases.put("no Id", doc(TYPE, BEGIN, END, sets(D1)));
        cases.put("no Type", doc(ID, BEGIN, END, sets(D1)));
        cases.put("no Begin", doc(ID, TYPE, END, sets(D1)));
        cases.put("no End", doc(ID, TYPE, BEGIN, sets(D1)));
        cases.put("no DataSets", doc(ID, TYPE, BEGIN, END));
        cases.put("Id twice", doc(ID, ID, TYPE, BEGIN, END, sets(D1)));
        cases.put("DataSets twice", doc(ID, TYPE, BEGIN, END, sets(D1), sets(D2)));
        cases.put("unknown element", doc(ID, TYPE, "<Unit>mm</Unit>", BEGIN, END, sets(D1)));
        cases.put("element after DataSets", doc(ID, TYPE, BEGIN, END, sets(D1), "<Extra/>"));
        cases.put("text in the root", doc(ID, "junk", TYPE, BEGIN, END, sets(D1)));
        cases.put("text in DataSets", doc(ID, TYPE, BEGIN, END, sets(D1, "junk")));
        cases.put("Data before Time", doc(ID, TYPE, BEGIN, END, sets("<Datum><Data>1</Data><Time>1</Time></Datum>")));
        cases.put("Datum without Data", doc(ID, TYPE, BEGIN, END, sets("<Datum><Time>1</Time></Datum>")));
        cases.put("Datum with two Times", doc(ID, TYPE, BEGIN, END, sets("<Datum><Time>1</Time><Time>2</Time><Data>1</Data></Datum>")));
        cases.put("element in Data", doc(ID, TYPE, BEGIN, END, sets("<Datum><Time>1</Time><Data><v>1</v></Data></Datum>")));
        cases.put("element in Id", doc("<Id><b>c</b></Id>", TYPE, BEGIN, END, sets(D1)));
        cases.put("Time outside Datum", doc(ID, TYPE, BEGIN, END, sets("<Time>1</Time>")));
        cases.put("attribute on Datum", doc(ID, TYPE, BEGIN, END, sets("<Datum unit=\"mm\"><Time>1</Time><Data>1</Data></Datum>")));
        cases.put("attribute on the root", HEAD + "<GenericTrajectory version=\"2\">" + ID + TYPE + BEGIN + END
                + sets(D1) + "</GenericTrajectory>\n");
        cases.put("other root", HEAD + "<Trajectory>" + ID + "</Trajectory>\n");

        for (Map.Entry<String, String> c : cases.entrySet()) {
            Path file = dir.resolve("trajectory.xml");
            Files.writeString(file, c.getValue());
            Xmllint.Result x = Xmllint.dtdValid(List.of(file));
            boolean xmllintAccepts = x.exit() == 0;
            boolean readerAccepts;
            String why = "";
            try {
                new GenericTrajectoryXMLFileReader().readFile(file);
                readerAccepts = true;
            } catch (StorageException e) {
                readerAccepts = false;
                why = e.getMessage();
            }
            assertEquals(xmllintAccepts, readerAccepts, c.getKey() + ": xmllint says " + x.output() + "; reader: " + why);
        }
    }
}
