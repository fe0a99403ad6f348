// FSGQL: the query language of fsg (meanings: docs/query-language.md).
// Regenerate the C++ parser with scripts/regenerate-grammar.sh after editing;
// a test fails when this file's SHA-256 and grammar/generated/ disagree.
grammar FSGQL;

// ---- statements --------------------------------------------------------------

query      : statement SEMI? EOF ;

statement
  : FIND (answer OF)? chain orderClause? sceneClause?                      # findStatement
  | COUNT (answer OF)? chain sceneClause?                                  # countStatement
  | EXPLAIN (FIND | COUNT)? (answer OF)? chain orderClause? sceneClause?   # explainStatement
  | SHOW nodeRef sceneClause?                                              # showStatement
  | PATH nodeRef sceneClause?                                              # pathStatement
  | chain orderClause? sceneClause?                                        # bareStatement
  ;

answer      : (role=ID COLON)? pattern ;
// `in scene "kitchen"`, or every scene of the database: `in all scenes`.
sceneClause : IN SCENE (STRING | ID | INT) | IN ALL SCENES ;

// ---- ordering: order by left, order by top to bottom, order by score desc ------

orderClause : ORDER BY orderKey (COMMA orderKey)* ;
orderKey
  : from=(LEFT | RIGHT | TOP | BOTTOM) (TO to=(LEFT | RIGHT | TOP | BOTTOM))?  # directionKey
  | anyWord dir=(ASC | DESC)?                                                  # valueKey
  ;
nodeRef     : NODEREF | INT | STRING ;

// ---- chains: a <- b, a <<- b, a -> b, with optional edge filters -------------

chain      : chainTerm (link chainTerm)* ;
link       : arrow edgeFilter? ;
arrow      : LARROW | LLARROW | RARROW | RRARROW ;
edgeFilter : LBRACK edgeCond (COMMA edgeCond)* RBRACK ;
edgeCond   : anyWord (cmpOp signedNumber)? ;

chainTerm  : term predicates? ;

// ---- terms -------------------------------------------------------------------

term       : (role=ID COLON)? pattern (attrFilter | selector)* ;
pattern    : STAR | EQ (STRING | labelWord) | STRING | labelWord | NODEREF ;
labelWord  : ID | softKeyword ;
attrFilter : LBRACE attrCond ((COMMA | AND) attrCond)* RBRACE ;
attrCond   : anyWord cmpOp signedNumber ;
cmpOp      : LT | LE | GT | GE | EQ | EQEQ | NE ;
signedNumber : MINUS? (INT | FLOAT) ;

// ---- ordinals and positions --------------------------------------------------

selector   : LBRACK selectorBody RBRACK ;
selectorBody
  : index                                         # indexSelector
  | (TOP | BOTTOM | LEFTMOST | RIGHTMOST | MIDDLE | FIRST) # extremeSelector
  | index FROM side=(TOP | BOTTOM | LEFT | RIGHT) # fromSelector
  | vert=(TOP | BOTTOM) horiz=(LEFT | RIGHT)      # cornerSelector
  | which=(LEFT | RIGHT | MIDDLE) COLUMN          # namedColumnSelector
  | COLUMN index                                  # columnSelector
  | which=(TOP | BOTTOM | MIDDLE) ROW             # namedRowSelector
  | ROW index                                     # rowSelector
  ;
index      : MINUS? INT | ORDINAL | LAST ;

// ---- spatial predicates: and / or / not / parentheses ------------------------

predicates : predOr ;
predOr     : predAnd (OR predAnd)* ;
predAnd    : predNot (AND predNot)* ;
predNot    : NOT predNot | LPAREN predOr RPAREN | predicate ;
predicate  : spatialOp distance? reference ;
spatialOp
  : NEAR | NEXT TO | ON | IN | INSIDE | ABOVE | BELOW
  | LEFT OF | RIGHT OF | NEAREST TO? | FARTHEST FROM
  ;
distance   : LPAREN (INT | FLOAT) unit=ID? RPAREN ;
reference  : term | LPAREN chain RPAREN ;

// Words that are keywords only in some positions and may still be labels.
softKeyword : TOP | BOTTOM | MIDDLE | LAST | FIRST | COLUMN | ROW | LEFTMOST | RIGHTMOST
            | FROM | REMOTE | PART | CONFIRMED | PROVISIONAL | ANY
            | ORDER | BY | ASC | DESC | ALL | SCENES ;
anyWord     : ID | softKeyword ;

// ---- tokens (keywords are case-insensitive) ----------------------------------

FIND : F I N D ;  COUNT : C O U N T ;  EXPLAIN : E X P L A I N ;  SHOW : S H O W ;  PATH : P A T H ;
IN : I N ;  SCENE : S C E N E ;  OF : O F ;
NEAR : N E A R ;  NEXT : N E X T ;  TO : T O ;  ON : O N ;  INSIDE : I N S I D E ;
ABOVE : A B O V E ;  BELOW : B E L O W ;  LEFT : L E F T ;  RIGHT : R I G H T ;
NEAREST : N E A R E S T ;  FARTHEST : F A R T H E S T ;  FROM : F R O M ;
AND : A N D ;  OR : O R ;  NOT : N O T ;
TOP : T O P ;  BOTTOM : B O T T O M ;  MIDDLE : M I D D L E ;  LAST : L A S T ;  FIRST : F I R S T ;
LEFTMOST : L E F T M O S T ;  RIGHTMOST : R I G H T M O S T ;  COLUMN : C O L U M N ;  ROW : R O W ;
REMOTE : R E M O T E ;  PART : P A R T ;  CONFIRMED : C O N F I R M E D ;
PROVISIONAL : P R O V I S I O N A L ;  ANY : A N Y ;
ORDER : O R D E R ;  BY : B Y ;  ASC : A S C ;  DESC : D E S C ;  ALL : A L L ;  SCENES : S C E N E S ;

LLARROW : '<<-' | '\u2190\u2190' ;
LARROW  : '<-' | '\u2190' ;
RRARROW : '->>' | '\u2192\u2192' ;
RARROW  : '->' | '\u2192' ;
LE : '<=' ;  GE : '>=' ;  NE : '!=' ;  EQEQ : '==' ;  LT : '<' ;  GT : '>' ;  EQ : '=' ;
MINUS : '-' ;  STAR : '*' ;  COLON : ':' ;  COMMA : ',' ;  SEMI : ';' ;
LBRACK : '[' ;  RBRACK : ']' ;  LBRACE : '{' ;  RBRACE : '}' ;  LPAREN : '(' ;  RPAREN : ')' ;

ORDINAL : [0-9]+ ('st' | 'nd' | 'rd' | 'th') ;
FLOAT   : [0-9]+ '.' [0-9]* | '.' [0-9]+ ;
INT     : [0-9]+ ;
STRING  : '"' (~["\\\r\n] | '\\' .)* '"' | '\'' (~['\\\r\n] | '\\' .)* '\'' ;
NODEREF : '#' [A-Za-z0-9_.:\-]+ ;
ID      : [\p{L}_] [\p{L}\p{N}_]* ;
WS      : [ \t\r\n]+ -> skip ;

fragment A : [aA] ; fragment B : [bB] ; fragment C : [cC] ; fragment D : [dD] ; fragment E : [eE] ;
fragment F : [fF] ; fragment G : [gG] ; fragment H : [hH] ; fragment I : [iI] ; fragment J : [jJ] ;
fragment K : [kK] ; fragment L : [lL] ; fragment M : [mM] ; fragment N : [nN] ; fragment O : [oO] ;
fragment P : [pP] ; fragment Q : [qQ] ; fragment R : [rR] ; fragment S : [sS] ; fragment T : [tT] ;
fragment U : [uU] ; fragment V : [vV] ; fragment W : [wW] ; fragment X : [xX] ; fragment Y : [yY] ;
fragment Z : [zZ] ;
